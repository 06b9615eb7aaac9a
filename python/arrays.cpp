#include "arrays.hpp"

#include "convert.hpp"

#include <pybind11/numpy.h>

#include <string>
#include <type_traits>

static_assert(sizeof(long) == 8, "numpy's 64-bit integers are read as long");

namespace psp_python {

namespace {

// A numpy array whose buffer we read exactly (floats, signed or unsigned integers).
bool numeric_array(py::handle h) {
  if (!py::isinstance<py::array>(h)) return false;
  const char kind = py::reinterpret_borrow<py::array>(h).dtype().kind();
  return kind == 'f' || kind == 'i' || kind == 'u';
}

// The entries of a numeric array, flattened in C order, as rationals.
// T is double, long or unsigned long: GMP sets each exactly.
template <class T>
std::vector<psp::Rat> read_buffer(const py::array& a, const char* what) {
  // forcecast only widens here (float16/32 -> float64, small ints -> 64 bits): exact.
  auto c = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!c) throw py::error_already_set();
  std::vector<psp::Rat> out(static_cast<size_t>(c.size()));
  const T* data = c.data();
  for (size_t i = 0; i < out.size(); ++i) {
    if constexpr (std::is_floating_point_v<T>)
      out[i] = rat_from_double(data[i], std::string(what) + " entry " + std::to_string(i));
    else
      out[i] = psp::Rat(psp::Int(data[i]));
  }
  return out;
}

std::vector<psp::Rat> numeric_entries(const py::array& a, const char* what) {
  const py::dtype dt = a.dtype();
  if (dt.kind() == 'f') {
    if (dt.itemsize() > 8) throw py::type_error(std::string(what) + ": long double arrays are not supported");
    return read_buffer<double>(a, what);
  }
  if (dt.kind() == 'u' && dt.itemsize() == 8) return read_buffer<unsigned long>(a, what);
  return read_buffer<long>(a, what);
}

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

std::vector<psp::Rat> rational_rows(py::handle rows, size_t width, const char* what) {
  if (numeric_array(rows)) {
    const py::array a = py::reinterpret_borrow<py::array>(rows);
    if (a.ndim() != 2 || static_cast<size_t>(a.shape(1)) != width)
      throw py::value_error(std::string(what) + ": expected shape (N, " + std::to_string(width) + "), got " +
                            shape_of(a));
    return numeric_entries(a, what);
  }
  if (!py::isinstance<py::sequence>(rows) || PyUnicode_Check(rows.ptr()))
    throw py::type_error(std::string(what) + ": expected an array or a sequence of rows");
  std::vector<psp::Rat> out;
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(rows);
  out.reserve(seq.size() * width);
  for (size_t i = 0; i < seq.size(); ++i) {
    const std::string name = std::string(what) + "[" + std::to_string(i) + "]";
    const py::object row = seq[i];
    if (!py::isinstance<py::sequence>(row) || PyUnicode_Check(row.ptr()) || py::len(row) != width)
      throw py::value_error(name + ": expected " + std::to_string(width) + " numbers");
    const py::sequence r = py::reinterpret_borrow<py::sequence>(row);
    for (size_t j = 0; j < width; ++j) out.push_back(to_rat(r[j], name + "[" + std::to_string(j) + "]"));
  }
  return out;
}

std::vector<psp::Point3> points(py::handle vertices) {
  std::vector<psp::Rat> v = rational_rows(vertices, 3, "vertices");
  std::vector<psp::Point3> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = {std::move(v[3 * i]), std::move(v[3 * i + 1]), std::move(v[3 * i + 2])};
  return out;
}

std::vector<std::vector<std::uint32_t>> faces(py::handle faces, size_t vertex_count, const std::string& name) {
  auto checked = [&](long long k, size_t face) {
    if (k < 0 || static_cast<unsigned long long>(k) >= vertex_count)
      throw psp::InputError(name, 0, "face " + std::to_string(face) + ": vertex index " + std::to_string(k) +
                                         " out of range (" + std::to_string(vertex_count) + " vertices)");
    return static_cast<std::uint32_t>(k);
  };
  auto index = [&](py::handle value, size_t face) {
    const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!i) throw py::error_already_set();
    int overflow = 0;
    const long long k = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    return checked(overflow ? -1 : k, face);
  };
  std::vector<std::vector<std::uint32_t>> out;
  if (py::isinstance<py::array>(faces)) {
    const py::array a = py::reinterpret_borrow<py::array>(faces);
    const char kind = a.dtype().kind();
    if ((kind != 'i' && kind != 'u') || a.ndim() != 2)
      throw py::type_error("faces: expected an integer array of shape (F, k), got dtype " +
                           std::string(py::str(a.dtype())) + " and shape " + shape_of(a));
    auto c = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
    const size_t f = static_cast<size_t>(c.shape(0)), k = static_cast<size_t>(c.shape(1));
    out.resize(f);
    for (size_t i = 0; i < f; ++i)
      for (size_t j = 0; j < k; ++j) out[i].push_back(checked(c.data()[i * k + j], i));
    return out;
  }
  if (!py::isinstance<py::sequence>(faces) || PyUnicode_Check(faces.ptr()))
    throw py::type_error("faces: expected an integer array or a sequence of index sequences");
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(faces);
  out.resize(seq.size());
  for (size_t i = 0; i < seq.size(); ++i) {
    const py::object face = seq[i];
    if (!py::isinstance<py::sequence>(face) || PyUnicode_Check(face.ptr()))
      throw py::type_error("faces[" + std::to_string(i) + "]: expected a sequence of vertex indices");
    for (const py::handle v : face) out[i].push_back(index(v, i));
  }
  return out;
}

std::vector<std::pair<psp::Point3, psp::Point3>> lines(py::handle lines) {
  std::vector<std::pair<psp::Point3, psp::Point3>> out;
  if (numeric_array(lines)) {
    py::array a = py::reinterpret_borrow<py::array>(lines);
    if (a.ndim() == 3 && a.shape(1) == 2 && a.shape(2) == 3)
      a = a.attr("reshape")(a.shape(0), 6);  // p then q, as in (N, 6)
    else if (!(a.ndim() == 2 && a.shape(1) == 6))
      throw py::value_error("lines: expected shape (N, 2, 3) or (N, 6), got " + shape_of(a));
    std::vector<psp::Rat> v = numeric_entries(a, "lines");
    out.resize(v.size() / 6);
    for (size_t i = 0; i < out.size(); ++i) {
      psp::Rat* r = &v[6 * i];
      out[i] = {{std::move(r[0]), std::move(r[1]), std::move(r[2])},
                {std::move(r[3]), std::move(r[4]), std::move(r[5])}};
    }
    return out;
  }
  // Anything else (lists, object arrays of Fractions): rows (p, q) or six numbers.
  if (!py::isinstance<py::sequence>(lines) || PyUnicode_Check(lines.ptr()))
    throw py::type_error("lines: expected an (N, 2, 3) or (N, 6) array or a sequence of lines");
  for (const py::handle row : lines) {
    const std::string name = "lines[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<py::sequence>(row) || PyUnicode_Check(row.ptr()))
      throw py::type_error(name + ": a line is (p, q) or six numbers");
    const py::sequence r = py::reinterpret_borrow<py::sequence>(row);
    if (r.size() == 2) {
      out.emplace_back(to_point(r[0], name + "[0]"), to_point(r[1], name + "[1]"));
    } else if (r.size() == 6) {
      std::vector<psp::Rat> c;
      for (size_t j = 0; j < 6; ++j) c.push_back(to_rat(r[j], name + "[" + std::to_string(j) + "]"));
      out.push_back({{c[0], c[1], c[2]}, {c[3], c[4], c[5]}});
    } else {
      throw py::value_error(name + ": a line is (p, q) or six numbers, got " + std::to_string(r.size()) + " items");
    }
  }
  return out;
}

}  // namespace psp_python
