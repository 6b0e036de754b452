// quadrotor_sim.core: the vehicle runtime for batch flights from Python:
// airframes, the World and its vehicles, the controllers and the sensors,
// batches as numpy arrays. Glue only over the core and control libraries.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"

namespace quadrotor_sim::python {

void bind_airframe(py::module_& m) {
  py::register_exception<AirframeError>(m, "AirframeError", PyExc_ValueError);
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::class_<Airframe>(m, "Airframe", "An airframe file, loaded and checked (load_airframe).")
      .def_readonly("source", &Airframe::source)
      .def_readonly("mass", &Airframe::mass)
      .def_readonly("gravity", &Airframe::gravity)
      .def_readonly("inertia", &Airframe::inertia)
      .def_readonly("ground_height", &Airframe::ground_height)
      .def_readonly("min_speed", &Airframe::min_speed)
      .def_readonly("max_speed", &Airframe::max_speed)
      .def_readonly("thrust_coefficient", &Airframe::thrust_coefficient)
      .def_readonly("torque_coefficient", &Airframe::torque_coefficient)
      .def_readonly("time_constant", &Airframe::time_constant)
      .def_readonly("rotor_inertia", &Airframe::rotor_inertia)
      .def_readonly("drag_linear", &Airframe::drag_linear)
      .def_readonly("drag_quadratic", &Airframe::drag_quadratic)
      .def_property_readonly("rotor_count", &Airframe::rotor_count)
      .def_property_readonly("randomised", &Airframe::randomised,
                             "Whether some key of the file is a distribution (its numbers are then the centres).")
      .def(
          "drawn",
          [](const Airframe& a) {
            py::dict out;  // in file order
            for (const auto& [key, value] : a.drawn) out[py::str(key)] = value;
            return out;
          },
          "A drawn airframe's drawn values, {dotted key: value} (World.airframe_of); {} for one not drawn.")
      .def(
          "draw",
          [](const Airframe& a, std::uint32_t seed, std::uint64_t index, std::uint64_t episode) {
            return draw_airframe(a, seed, index, episode);
          },
          py::arg("seed"), py::arg("index"), py::arg("episode") = 0,
          "The draw a World of that seed gives its vehicle `index` in `episode` (draw_airframe); the "
          "airframe itself when it is not randomised.")
      .def(
          "hover_speeds", [](const Airframe& a) { return Eigen::VectorXd(Allocation(a).hover_speeds(a)); },
          "Rotor speeds (rad/s) for thrust m g and no torque.");
  m.def("load_airframe", &load_airframe, py::arg("path"),
        "Reads an airframe YAML file; AirframeError (a ValueError) names the file and the key.");
  m.def("parse_airframe", &parse_airframe, py::arg("yaml_text"), py::arg("source"),
        "The same from YAML text; `source` names it in errors.");
  m.def(
      "quaternions_from_euler",
      [](const Eigen::VectorXd& phi, const Eigen::VectorXd& theta, const Eigen::VectorXd& psi) {
        if (theta.size() != phi.size() || psi.size() != phi.size()) {
          throw py::value_error("quaternions_from_euler: " + std::to_string(phi.size()) + " rolls, " +
                                std::to_string(theta.size()) + " pitches and " + std::to_string(psi.size()) +
                                " yaws: they must be as many");
        }
        Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> q(phi.size(), 4);
        for (Eigen::Index i = 0; i < phi.size(); ++i) {
          const Eigen::Quaterniond e = quaternion_from_euler({phi(i), theta(i), psi(i)});
          q.row(i) << e.w(), e.x(), e.y(), e.z();
        }
        return q;
      },
      py::arg("roll"), py::arg("pitch"), py::arg("yaw"),
      "(w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll), a row per angle triple (the core's "
      "quaternion_from_euler).");
}

}  // namespace quadrotor_sim::python

PYBIND11_MODULE(core, m) {
  m.doc() = "The quadrotor_sim vehicle runtime for batch flights: M vehicles, numpy batches.";
  namespace qp = quadrotor_sim::python;
  qp::bind_airframe(m);
  qp::bind_world(m);
  qp::bind_control(m);
}
