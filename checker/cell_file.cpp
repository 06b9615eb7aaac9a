#include "checker/cell_file.hpp"

#include "checker/lines.hpp"
#include "checker/visible_leaves.hpp"

#include <sstream>
#include <vector>

namespace psp::check {

CellCorners read_cell_file(std::istream& in, const std::string& name) {
  // The whole file, bounded, before a line is parsed.
  std::string text(kMaxCellBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxCellBytes)
    throw Reject{name + ": longer than " + std::to_string(kMaxCellBytes) + " bytes: not a cell file", true};
  std::istringstream body(text);
  Lines lines(body, name);
  std::vector<std::string> tok;
  if (!lines.next(tok)) lines.malformed("empty; expected 'PSPCELL 1.0'");
  if (tok[0] != "PSPCELL" || tok.size() != 2) lines.malformed("expected 'PSPCELL 1.0', found '" + tok[0] + "'");
  if (tok[1].rfind("1.", 0) != 0) lines.malformed("unsupported PSPCELL version '" + tok[1] + "' (1.x)");
  auto corner = [&](const char* keyword) {
    lines.expect(tok, keyword, 4);
    Rat v[3];
    for (int a = 0; a < 3; ++a) {
      const std::string& s = tok[static_cast<size_t>(a) + 1];
      if (s.size() > visible::kMaxNumberChars)
        lines.malformed(std::string(keyword) + ": a number of more than " + std::to_string(visible::kMaxNumberChars) +
                        " characters");
      v[a] = lines.rational(s);
    }
    return Point3{v[0], v[1], v[2]};
  };
  CellCorners c;
  c.lo = corner("lo");
  c.hi = corner("hi");
  if (!(c.lo.x < c.hi.x)) lines.fail("the cell is empty: lo's x is not below hi's");
  if (!(c.lo.y < c.hi.y)) lines.fail("the cell is empty: lo's y is not below hi's");
  if (!(c.lo.z < c.hi.z)) lines.fail("the cell is empty: lo's z is not below hi's");
  if (!lines.next(tok)) lines.malformed("file ends; expected 'end'");
  if (tok[0] != "end" || tok.size() != 1) lines.malformed("expected 'end', found '" + tok[0] + "'");
  if (lines.next(tok)) lines.malformed("unexpected '" + tok[0] + "' after 'end'");
  return c;
}

}  // namespace psp::check
