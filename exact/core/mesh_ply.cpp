// The PLY reader (ascii, binary little and big endian): vertices from the
// element 'vertex' (x, y, z of any numeric type), faces from the list
// 'vertex_indices' of the element 'face'; other properties and elements are
// skipped by their declared types.
//
// Exactness: an ASCII value is its decimal text read exactly ("0.1" is
// 1/10, as in OFF and OBJ); a binary float or double is the binary number
// it stores (a float widens to double exactly, and mpq_set_d is exact), never
// a decimal rounding of it. NaN and infinities are errors.
//
// Hostile files: before anything is read or reserved, the element counts
// are checked against the bytes that follow the header (each record takes
// at least Element::min_record_bytes), and a list count against the bytes
// left; every error names the line (ascii) or the byte offset and the record
// (binary).
#include "exact/core/mesh.hpp"
#include "exact/core/ply_header.hpp"
#include "exact/core/text_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace psp {

namespace {

using ply::Element;
using ply::Property;
using ply::Type;

// One value of a binary record: an integer or a double, as stored.
struct Value {
  bool integral = true;
  long long i = 0;  // integral types (uint32 fits)
  double d = 0;     // floating types, widened exactly
};

class BodyReader {
 public:
  BodyReader(text::LineReader& in, const std::string& name, const ply::Header& h, std::size_t bytes)
      : in_(in), name_(name), h_(h), binary_(h.format != MeshFormat::PlyAscii),
        big_(h.format == MeshFormat::PlyBinaryBig), start_(in.offset()),
        // What follows the header; 0 when the size is unknown (a pipe).
        left_(bytes > start_ ? bytes - start_ : 0), known_(bytes > 0) {}

  Mesh read() {
    check_counts();
    Mesh mesh;
    mesh.source = name_;
    mesh.format = h_.format;
    mesh.groups = {"all"};
    mesh.hints = h_.hints;
    auto table = std::make_shared<PolygonVertices::Table>();
    mesh.vertices = table;
    nv_ = h_.vertex >= 0 ? h_.elements[h_.vertex].count : 0;
    for (int e = 0; e < static_cast<int>(h_.elements.size()); ++e) {
      const Element& el = h_.elements[e];
      if (el.properties.empty()) continue;  // records of no values take no bytes or tokens
      const size_t reserve = static_cast<size_t>(std::min<std::uint64_t>(el.count, room(el)));
      if (e == h_.vertex) table->reserve(reserve);
      if (e == h_.face) mesh.faces.reserve(reserve);
      for (std::uint64_t r = 0; r < el.count; ++r) {
        begin_record(el, r);
        if (e == h_.vertex) table->push_back(vertex(el));
        else if (e == h_.face) mesh.faces.push_back(face(el));
        else skip(el);
        end_record(el);
      }
    }
    finish();
    return mesh;
  }

 private:
  // ---- Places and errors ----
  std::string where() const {
    return std::string(binary_ ? "byte " + std::to_string(value_at_) + " (" : "") + el_->name + " " +
           std::to_string(record_) + " of " + std::to_string(el_->count) + (binary_ ? ")" : "");
  }
  [[noreturn]] void fail(const std::string& what) const {
    if (binary_) throw InputError(name_, 0, where() + ": " + what);
    throw InputError(name_, in_.number(), el_->name + " " + std::to_string(record_) + ": " + what);
  }

  // Records the smallest input could hold; no more is reserved.
  std::uint64_t room(const Element& el) const {
    const std::uint64_t m = el.min_record_bytes(binary_);
    return known_ && m > 0 ? left_ / m + 1 : 0;
  }

  void check_counts() const {
    if (!known_) return;
    std::uint64_t need = 0;
    for (const Element& el : h_.elements) {
      const std::uint64_t m = el.min_record_bytes(binary_);
      if (m == 0) continue;
      if (el.count > (left_ - std::min(need, left_)) / m)
        throw InputError(name_, el.line,
                         "element " + el.name + " claims " + std::to_string(el.count) +
                             " records of at least " + std::to_string(m) + " bytes each" +
                             (binary_ ? "" : " as text") + ", but only " + std::to_string(left_) +
                             " bytes follow the header" + (need ? " (and the elements before it take " +
                                                                      std::to_string(need) + ")" : ""));
      need += el.count * m;
    }
  }

  // ---- Records ----
  void begin_record(const Element& el, std::uint64_t r) {
    el_ = &el;
    record_ = r;
    record_at_ = value_at_ = in_.offset();
    if (binary_) return;
    std::string_view line;
    do {
      if (!in_.next(line))
        throw InputError(name_, in_.number(),
                         "the file ends after " + std::to_string(r) + " of " + std::to_string(el.count) +
                             " " + el.name + " records");
      text::split(line, tokens_);
    } while (tokens_.empty());
    next_token_ = 0;
  }
  void end_record(const Element& el) {
    if (binary_ || next_token_ == tokens_.size()) return;
    fail("the record has " + std::to_string(tokens_.size()) + " values, more than its " +
         std::to_string(el.properties.size()) + " properties take");
  }
  void finish() {
    if (binary_) {
      const std::string_view rest = in_.bytes(1);
      if (!rest.empty())
        throw InputError(name_, 0, "byte " + std::to_string(in_.offset() - 1) +
                                       ": unexpected data after the last element");
      return;
    }
    std::string_view line;
    while (in_.next(line)) {
      text::split(line, tokens_);
      if (!tokens_.empty()) throw InputError(name_, in_.number(), "unexpected content after the last element");
    }
  }

  // ---- Values ----
  std::string_view token(const Property& p) {
    if (next_token_ >= tokens_.size())
      fail("the record ends before its property '" + p.name + "' (" + std::to_string(tokens_.size()) +
           " values)");
    return tokens_[next_token_++];
  }
  Value binary_value(Type t, const Property& p) {
    const std::size_t n = ply::size_of(t);
    value_at_ = in_.offset();
    const std::string_view b = in_.bytes(n);
    if (b.size() < n)
      fail("the file ends inside property '" + p.name + "' (" + std::to_string(b.size()) + " of its " +
           std::to_string(n) + " bytes)");
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto byte = static_cast<unsigned char>(b[big_ ? k : n - 1 - k]);
      u = (u << 8) | byte;
    }
    Value v;
    if (t == Type::Float32) {
      const auto bits = static_cast<std::uint32_t>(u);
      float f;
      std::memcpy(&f, &bits, 4);
      v.integral = false;
      v.d = static_cast<double>(f);
    } else if (t == Type::Float64) {
      std::memcpy(&v.d, &u, 8);
      v.integral = false;
    } else if (ply::is_signed(t) && (u >> (8 * n - 1)) != 0) {
      v.i = static_cast<long long>(u) - (static_cast<long long>(1) << (8 * n));  // two's complement
    } else {
      v.i = static_cast<long long>(u);
    }
    return v;
  }
  // A list count or an index: a non-negative integer.
  std::uint64_t integer(Type t, const Property& p, const char* what) {
    if (binary_) {
      const Value v = binary_value(t, p);
      if (v.i < 0) fail(std::string(what) + " " + std::to_string(v.i) + " is negative");
      return static_cast<std::uint64_t>(v.i);
    }
    return ascii_integer(token(p), what);
  }
  // ASCII numbers, with the number length limit; errors name the record.
  Rat ascii_number(std::string_view s, const std::string& what) {
    if (s.size() > kMaxNumberChars)
      fail(what + ": the number has " + std::to_string(s.size()) + " characters, more than the limit of " +
           std::to_string(kMaxNumberChars));
    ParsedRational r = parse_rational(s);
    if (!r.ok) fail(what + ": " + r.error);
    return std::move(r.value);
  }
  std::uint64_t ascii_integer(std::string_view s, const std::string& what) {
    const Rat r = ascii_number(s, what);
    if (r.get_den() != 1 || r < 0 || !r.get_num().fits_ulong_p())
      fail(what + " '" + std::string(s) + "' is not a non-negative integer");
    return r.get_num().get_ui();
  }
  Rat coordinate(Type t, const Property& p) {
    if (!binary_) {
      const std::string_view s = token(p);
      Rat r = ascii_number(s, p.name + " coordinate");
      if (ply::is_integral(t) && r.get_den() != 1)
        fail(p.name + " coordinate '" + std::string(s) + "' is not an integer (property " +
             ply::name_of(t) + " " + p.name + ")");
      return r;
    }
    const Value v = binary_value(t, p);
    if (v.integral) return Rat(Int(static_cast<long>(v.i)));
    if (!std::isfinite(v.d)) fail(p.name + " coordinate is " + (std::isnan(v.d) ? "NaN" : "infinite"));
    Rat r;
    mpq_set_d(r.get_mpq_t(), v.d);  // exact: every finite double is a dyadic rational
    return r;
  }
  void skip_value(Type t, const Property& p) {
    if (binary_) {
      value_at_ = in_.offset();
      const std::size_t n = ply::size_of(t);
      if (in_.bytes(n).size() < n) fail("the file ends inside property '" + p.name + "'");
    } else {
      token(p);
    }
  }
  // A list's count, checked against what is left of the record or file.
  std::uint64_t list_count(const Property& p) {
    const std::uint64_t k = integer(p.count, p, "list count");
    if (binary_) {
      const std::uint64_t each = ply::size_of(p.value);
      const std::uint64_t used = in_.offset() - start_;
      if (known_ && k > (left_ - std::min(used, left_)) / each)
        fail("list '" + p.name + "' claims " + std::to_string(k) + " values of " + std::to_string(each) +
             " bytes, more than the " + std::to_string(left_ - std::min(used, left_)) + " bytes left");
    } else if (k > tokens_.size() - next_token_) {
      fail("list '" + p.name + "' claims " + std::to_string(k) + " values, the record has " +
           std::to_string(tokens_.size() - next_token_) + " after the count");
    }
    return k;
  }
  void skip_property(const Property& p) {
    if (!p.list) return skip_value(p.value, p);
    const std::uint64_t k = list_count(p);
    if (!binary_) {
      next_token_ += k;
      return;
    }
    std::uint64_t left = k * ply::size_of(p.value);
    while (left > 0) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, std::size_t{1} << 20));
      value_at_ = in_.offset();
      if (in_.bytes(n).size() < n) fail("the file ends inside list '" + p.name + "'");
      left -= n;
    }
  }

  Point3 vertex(const Element& el) {
    Point3 v;
    for (int k = 0; k < static_cast<int>(el.properties.size()); ++k) {
      const Property& p = el.properties[k];
      if (k == h_.x) v.x = coordinate(p.value, p);
      else if (k == h_.y) v.y = coordinate(p.value, p);
      else if (k == h_.z) v.z = coordinate(p.value, p);
      else skip_property(p);
    }
    return v;
  }
  MeshFace face(const Element& el) {
    MeshFace f;
    f.byte = record_at_;
    if (!binary_) f.line = in_.number();
    for (int k = 0; k < static_cast<int>(el.properties.size()); ++k) {
      const Property& p = el.properties[k];
      if (k != h_.indices) {
        skip_property(p);
        continue;
      }
      const std::uint64_t n = list_count(p);
      // Checked against the bytes left when the size is known; from a pipe
      // the list grows as its values arrive.
      f.index.reserve(static_cast<std::size_t>(known_ || !binary_ ? n : std::min<std::uint64_t>(n, 1024)));
      for (std::uint64_t j = 0; j < n; ++j) {
        const std::uint64_t i = integer(p.value, p, "vertex index");
        if (i >= nv_)
          fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv_) + " vertices)");
        f.index.push_back(static_cast<std::uint32_t>(i));
      }
    }
    return f;
  }
  void skip(const Element& el) {
    for (const Property& p : el.properties) skip_property(p);
  }

  text::LineReader& in_;
  const std::string& name_;
  const ply::Header& h_;
  const bool binary_, big_;
  const std::uint64_t start_, left_;
  const bool known_;
  std::uint64_t nv_ = 0;
  const Element* el_ = nullptr;
  std::uint64_t record_ = 0, record_at_ = 0, value_at_ = 0;
  std::vector<std::string_view> tokens_;
  std::size_t next_token_ = 0;
};

}  // namespace

Mesh read_ply_mesh(text::LineReader& in, const std::string& name, std::size_t bytes) {
  const ply::Header h = ply::read_header(in, name);
  return BodyReader(in, name, h, bytes).read();
}

}  // namespace psp
