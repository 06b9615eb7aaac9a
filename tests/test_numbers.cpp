#include "exact/core/numbers.hpp"

#include <catch2/catch.hpp>

using namespace psp;

TEST_CASE("rationals parse exactly from integers, decimals and fractions", "[exact][parse]") {
  using Row = std::tuple<std::string, Rat>;
  auto row = GENERATE(table<std::string, Rat>({
      Row{"12", Rat(12)},
      Row{"-7", Rat(-7)},
      Row{"+3", Rat(3)},
      Row{"0.1", Rat(1, 10)},
      Row{"-2.5", Rat(-5, 2)},
      Row{".5", Rat(1, 2)},
      Row{"5.", Rat(5)},
      Row{"1e3", Rat(1000)},
      Row{"2.5E-2", Rat(1, 40)},
      Row{"3/6", Rat(1, 2)},
      Row{"-3/2", Rat(-3, 2)},
      Row{"123456789012345678901234567890", Rat(Int("123456789012345678901234567890"))},
  }));
  CAPTURE(std::get<0>(row));
  auto r = parse_rational(std::get<0>(row));
  REQUIRE(r.ok);
  CHECK(r.value == std::get<1>(row));
}

TEST_CASE("malformed numbers are rejected with a reason", "[exact][parse]") {
  auto text = GENERATE(as<std::string>{}, "", "abc", "1/0", "1/", "/2", "1.2.3", "1e", "--1",
                       "1/-2", "0x10", "1,5", "nan", "inf", "1e999999", ".", "-");
  CAPTURE(text);
  auto r = parse_rational(text);
  CHECK_FALSE(r.ok);
  CHECK_FALSE(r.error.empty());
}

TEST_CASE("decimals are never rounded through double", "[exact][parse]") {
  auto r = parse_rational("0.30000000000000000000000000000000000001");
  REQUIRE(r.ok);
  CHECK(r.value != Rat(3, 10));
  CHECK(r.value - Rat(3, 10) == Rat(1, Int("100000000000000000000000000000000000000")));
}
