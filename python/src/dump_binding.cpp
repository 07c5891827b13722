// sandpile.DumpReader, sandpile.Snapshot, measure_pile and pile_membership: the analysis'
// LAMMPS dump reader (plain or gzipped, analysis/src/io/lammps_dump.hpp) and libsandpile's pile
// observables (SPEC section 2, the one pile rule of sandpile/pile_rule.hpp) on numpy arrays.
// A snapshot's arrays are views of its own storage; the arrays given to measure_pile are read
// in place when they are contiguous and of the right type (else converted once).
#include "bindings.hpp"
#include "to_python.hpp"

#include "io/lammps_dump.hpp"

#include <sandpile/pile.hpp>

#include <pybind11/numpy.h>

#include <memory>

namespace py = pybind11;

namespace sandpile::python {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ids = py::array_t<long, py::array::c_style | py::array::forcecast>;
using Flags = py::array_t<bool, py::array::c_style | py::array::forcecast>;

// One dump file read snapshot by snapshot (a Python iterator).
class DumpFile {
public:
  DumpFile(std::string path, int floor_type) : path_(std::move(path)), reader_(path_, floor_type) {}
  std::unique_ptr<DumpSnapshot> next()
  {
    auto snap = std::make_unique<DumpSnapshot>();
    if (!reader_.next(*snap)) throw py::stop_iteration();
    return snap;
  }
  const std::string &path() const { return path_; }
  const DumpReader &reader() const { return reader_; }

private:
  std::string path_;
  DumpReader reader_;
};

py::array_t<bool> fixed_flags(const DumpSnapshot &s)
{
  const std::size_t n = s.discs.x.size();
  py::array_t<bool> out(n);
  auto f = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i)
    f(static_cast<py::ssize_t>(i)) = i < s.discs.fixed.size() && s.discs.fixed[i] != 0;
  return out;
}

// The arrays of measure_pile(x, y, vx, vy, omega, radius, mass, id, fixed), checked to be 1-D
// and of one length, as a DiscView into them (they stay alive as long as this object).
class DiscArrays {
public:
  DiscArrays(const std::vector<std::pair<const char *, py::handle>> &doubles, py::handle id,
             py::handle fixed)
  {
    for (const auto &[name, value] : doubles) {
      auto a = Doubles::ensure(value);
      if (!a) throw py::type_error(std::string(name) + " is not an array of numbers");
      check_length(name, a);
      arrays_.push_back(std::move(a));
    }
    view_.n = n_;
    const double **members[] = {&view_.x,     &view_.y,      &view_.vx,  &view_.vy,
                                &view_.omega, &view_.radius, &view_.mass};
    for (std::size_t k = 0; k < arrays_.size(); ++k) *members[k] = arrays_[k].data();
    if (!id.is_none()) {
      ids_ = Ids::ensure(id);
      if (!ids_) throw py::type_error("id is not an array of integers");
      check_length("id", ids_);
      view_.id = ids_.data();
    }
    if (!fixed.is_none()) {
      flags_ = Flags::ensure(fixed);
      if (!flags_) throw py::type_error("fixed is not an array of booleans");
      check_length("fixed", flags_);
      view_.fixed = reinterpret_cast<const char *>(flags_.data());
    }
  }
  const DiscView &view() const { return view_; }

private:
  void check_length(const char *name, const py::array &a)
  {
    if (a.ndim() != 1)
      throw std::invalid_argument(std::string(name) + " has " + std::to_string(a.ndim()) +
                                  " dimensions, not 1");
    const auto n = static_cast<std::size_t>(a.size());
    if (first_ == nullptr) {
      first_ = name;
      n_ = n;
    } else if (n != n_) {
      throw std::invalid_argument(std::string(name) + " has " + std::to_string(n) + " values, " +
                                  first_ + " " + std::to_string(n_));
    }
  }
  std::vector<Doubles> arrays_;
  Ids ids_;
  Flags flags_;
  const char *first_ = nullptr;
  std::size_t n_ = 0;
  DiscView view_;
};

DiscArrays disc_arrays(py::handle x, py::handle y, py::handle vx, py::handle vy, py::handle omega,
                       py::handle radius, py::handle mass, py::handle id, py::handle fixed)
{
  return DiscArrays({{"x", x},
                     {"y", y},
                     {"vx", vx},
                     {"vy", vy},
                     {"omega", omega},
                     {"radius", radius},
                     {"mass", mass}},
                    id, fixed);
}

std::string describe(const PileObservables &p)
{
  return "<sandpile.PileObservables x_top=" + std::to_string(p.x_top) +
         " y_top=" + std::to_string(p.y_top) + " K_l=" + std::to_string(p.K_l) +
         " K_r=" + std::to_string(p.K_r) + " n_pile=" + std::to_string(p.n_pile) +
         " top_id=" + std::to_string(p.top_id) + ">";
}

py::array_t<bool> membership_array(const std::vector<char> &in_pile)
{
  py::array_t<bool> out(in_pile.size());
  auto f = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < in_pile.size(); ++i) f(static_cast<py::ssize_t>(i)) = in_pile[i] != 0;
  return out;
}

} // namespace

void bind_dump(py::module_ &m)
{
  py::class_<PileObservables>(m, "PileObservables",
                              "The pile observables of one snapshot (SPEC section 2), as "
                              "measure_pile finds them:\nx_top, y_top (the top disc's centre), "
                              "K_l, K_r (the kinetic energies left of -w and right of w), "
                              "n_pile (discs in the pile) and top_id (the top disc's atom ID).")
      .def_readonly("x_top", &PileObservables::x_top)
      .def_readonly("y_top", &PileObservables::y_top)
      .def_readonly("K_l", &PileObservables::K_l)
      .def_readonly("K_r", &PileObservables::K_r)
      .def_readonly("n_pile", &PileObservables::n_pile)
      .def_readonly("top_id", &PileObservables::top_id)
      .def("__repr__", &describe);

  // The arrays of a snapshot: views kept alive by the snapshot object.
  auto view = [](auto member) {
    return [member](py::object self) {
      return array_view(self.cast<const DumpSnapshot &>().discs.*member, self);
    };
  };
  py::class_<DumpSnapshot>(m, "Snapshot",
                           "One snapshot of a dump, as DumpReader gives it: timestep, time and "
                           "has_time (whether the dump gave ITEM: TIME),\nlen() discs and their "
                           "numpy arrays x, y, vx, vy, omega, radius, mass (float64), id, type "
                           "(int64) and fixed\n(bool: the floor), views kept alive by the "
                           "snapshot.")
      .def_readonly("timestep", &DumpSnapshot::timestep)
      .def_readonly("time", &DumpSnapshot::time)
      .def_readonly("has_time", &DumpSnapshot::has_time)
      .def("__len__", [](const DumpSnapshot &s) { return s.discs.x.size(); })
      .def_property_readonly("x", view(&DiscState::x))
      .def_property_readonly("y", view(&DiscState::y))
      .def_property_readonly("vx", view(&DiscState::vx))
      .def_property_readonly("vy", view(&DiscState::vy))
      .def_property_readonly("omega", view(&DiscState::omega))
      .def_property_readonly("radius", view(&DiscState::radius))
      .def_property_readonly("mass", view(&DiscState::mass))
      .def_property_readonly("id", view(&DiscState::id))
      .def_property_readonly(
          "type",
          [](py::object self) { return array_view(self.cast<const DumpSnapshot &>().type, self); })
      .def_property_readonly("fixed", &fixed_flags)
      .def("__repr__", [](const DumpSnapshot &s) {
        return "<sandpile.Snapshot timestep " + std::to_string(s.timestep) + ", time " +
               std::to_string(s.time) + ", " + std::to_string(s.discs.x.size()) + " discs>";
      });

  // (sandpile.DumpReader is a subclass of this one, with its docstring:
  // python/sandpile/__init__.py)
  py::class_<DumpFile>(m, "DumpReader")
      .def(py::init([](py::handle path, int floor_type) {
             return std::make_unique<DumpFile>(path_string(path), floor_type);
           }),
           py::arg("path"), py::arg("floor_type") = 1)
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &DumpFile::next)
      .def_property_readonly("path", &DumpFile::path)
      .def_property_readonly("bytes", [](const DumpFile &d) { return d.reader().bytes(); })
      .def_property_readonly("text_bytes",
                             [](const DumpFile &d) { return d.reader().text_bytes(); })
      .def_property_readonly("compressed",
                             [](const DumpFile &d) { return d.reader().compressed(); })
      .def_property_readonly("coordinate_digits",
                             [](const DumpFile &d) { return d.reader().coordinate_digits(); })
      .def_property_readonly("low_precision",
                             [](const DumpFile &d) { return d.reader().low_precision(); })
      .def("__repr__", [](const DumpFile &d) { return "<sandpile.DumpReader " + d.path() + ">"; });

  m.def(
      "measure_pile",
      [](const DumpSnapshot &s, double strip_half_width) {
        return measure_pile(s.discs, strip_half_width);
      },
      py::arg("snapshot"), py::arg("strip_half_width") = 1.0);
  m.def(
      "measure_pile",
      [](py::handle x, py::handle y, py::handle vx, py::handle vy, py::handle omega,
         py::handle radius, py::handle mass, py::handle id, py::handle fixed,
         double strip_half_width) {
        const DiscArrays a = disc_arrays(x, y, vx, vy, omega, radius, mass, id, fixed);
        return measure_pile(a.view(), strip_half_width);
      },
      py::arg("x"), py::arg("y"), py::arg("vx"), py::arg("vy"), py::arg("omega"), py::arg("radius"),
      py::arg("mass"), py::arg("id") = py::none(), py::arg("fixed") = py::none(),
      py::arg("strip_half_width") = 1.0);
  m.def(
      "pile_membership",
      [](const DumpSnapshot &s) { return membership_array(pile_membership(s.discs)); },
      py::arg("snapshot"));
  m.def(
      "pile_membership",
      [](py::handle x, py::handle y, py::handle radius, py::handle fixed) {
        // the membership needs positions and radii only; the other arrays are not read
        const DiscArrays a = disc_arrays(x, y, x, x, x, radius, radius, py::none(), fixed);
        return membership_array(pile_membership(a.view()));
      },
      py::arg("x"), py::arg("y"), py::arg("radius"), py::arg("fixed") = py::none());
}

} // namespace sandpile::python
