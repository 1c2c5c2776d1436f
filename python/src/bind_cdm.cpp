/// @file bind_cdm.cpp
/// CCSDS Conjunction Data Messages: the full-fidelity record, KVN/XML reading, KVN writing,
/// and the conversion to the SI, inertial Conjunction.

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "cavoid/conjunction/cdm.hpp"

namespace cavoid::python {

namespace {

void bind_cdm_types(py::module_& m) {
  py::class_<CdmEntry>(m, "CdmEntry", "A KEY = value [unit] line kept but not interpreted.")
      .def(py::init([](std::string key, std::string value, std::string unit) {
             CdmEntry e;
             e.key = std::move(key), e.value = std::move(value), e.unit = std::move(unit);
             return e;
           }),
           py::arg("key"), py::arg("value"), py::arg("unit") = "")
      .def_readwrite("key", &CdmEntry::key)
      .def_readwrite("value", &CdmEntry::value, "as written")
      .def_readwrite("unit", &CdmEntry::unit, "as written between brackets, '' if none")
      .def_readwrite("line", &CdmEntry::line, "source line (0 if built in code)")
      .def("__eq__", [](const CdmEntry& a, const CdmEntry& b) { return a == b; })
      .def("__repr__", [](const CdmEntry& e) {
        return ReprBuilder("CdmEntry").field("key", e.key).field("value", e.value).field("unit", e.unit).str();
      });
  py::class_<CdmBlock>(m, "CdmBlock", "A block's COMMENT lines and its uninterpreted keywords, in order.")
      .def(py::init<>())
      .def_readwrite("comments", &CdmBlock::comments)
      .def_readwrite("entries", &CdmBlock::entries)
      .def(
          "find",
          [](const CdmBlock& b, const std::string& key) -> std::optional<CdmEntry> {
            const CdmEntry* e = b.find(key);
            return e ? std::optional<CdmEntry>(*e) : std::nullopt;
          },
          py::arg("key"), "The entry with this key (a copy), or None.")
      .def("__eq__", [](const CdmBlock& a, const CdmBlock& b) { return a == b; });

  py::class_<CdmObject>(m, "CdmObject", "One object's segment of a CDM, in the message's units ([km], [km/s]).")
      .def(py::init<>())
      .def_readwrite("object", &CdmObject::object, "'OBJECT1' or 'OBJECT2'")
      .def_readwrite("object_designator", &CdmObject::object_designator)
      .def_readwrite("catalog_name", &CdmObject::catalog_name)
      .def_readwrite("object_name", &CdmObject::object_name)
      .def_readwrite("international_designator", &CdmObject::international_designator)
      .def_readwrite("ephemeris_name", &CdmObject::ephemeris_name)
      .def_readwrite("covariance_method", &CdmObject::covariance_method)
      .def_readwrite("maneuverable", &CdmObject::maneuverable)
      .def_readwrite("ref_frame", &CdmObject::ref_frame)
      .def_readwrite("metadata", &CdmObject::metadata)
      .def_readwrite("od_parameters", &CdmObject::od_parameters)
      .def_readwrite("additional_parameters", &CdmObject::additional_parameters)
      .def_readwrite("hbr_m", &CdmObject::hbr_m, "CDM 2.0 HBR [m] or None")
      .def_readwrite("position_km", &CdmObject::position_km, "(3,) [km] in REF_FRAME")
      .def_readwrite("velocity_kmps", &CdmObject::velocity_kmps, "(3,) [km/s] in REF_FRAME")
      .def_readwrite("state_vector", &CdmObject::state_vector)
      .def_readwrite("covariance", &CdmObject::covariance, "(9, 9) symmetric RTN covariance [m**2, m**2/s, ...]")
      .def_readwrite("has_drag_row", &CdmObject::has_drag_row)
      .def_readwrite("has_srp_row", &CdmObject::has_srp_row)
      .def_readwrite("has_thrust_row", &CdmObject::has_thrust_row)
      .def_readwrite("covariance_block", &CdmObject::covariance_block)
      .def_readwrite("covariance_extra", &CdmObject::covariance_extra)
      .def("covariance_rtn_6x6", &CdmObject::covariance_rtn_6x6, "(6, 6) position-velocity block")
      .def("__eq__", [](const CdmObject& a, const CdmObject& b) { return a == b; })
      .def("__repr__", [](const CdmObject& o) {
        return ReprBuilder("CdmObject")
            .field("object", o.object)
            .field("object_designator", o.object_designator)
            .field("object_name", o.object_name)
            .field("ref_frame", o.ref_frame)
            .str();
      });

  py::class_<Cdm>(m, "Cdm", "One Conjunction Data Message as written (CCSDS 508.0-B-1 / 2.0 draft), message units.")
      .def(py::init<>())
      .def_readwrite("source", &Cdm::source)
      .def_readwrite("version", &Cdm::version)
      .def_readwrite("creation_date", &Cdm::creation_date)
      .def_readwrite("originator", &Cdm::originator)
      .def_readwrite("message_for", &Cdm::message_for)
      .def_readwrite("message_id", &Cdm::message_id)
      .def_readwrite("header", &Cdm::header)
      .def_readwrite("tca", &Cdm::tca, "TCA as written (UTC)")
      .def_readwrite("miss_distance_m", &Cdm::miss_distance_m, "[m] or None")
      .def_readwrite("relative_speed_mps", &Cdm::relative_speed_mps, "[m/s] or None")
      .def_readwrite("relative_position_rtn_m", &Cdm::relative_position_rtn_m, "(3,) [m] or None")
      .def_readwrite("relative_velocity_rtn_mps", &Cdm::relative_velocity_rtn_mps, "(3,) [m/s] or None")
      .def_readwrite("collision_probability", &Cdm::collision_probability)
      .def_readwrite("collision_probability_method", &Cdm::collision_probability_method)
      .def_readwrite("relative", &Cdm::relative)
      .def_readwrite("object1", &Cdm::object1)
      .def_readwrite("object2", &Cdm::object2)
      .def_readwrite("hbr_comment_m", &Cdm::hbr_comment_m, "combined HBR [m] from a COMMENT HBR line, or None")
      .def_readwrite("warnings", &Cdm::warnings)
      .def_readwrite("tca_line", &Cdm::tca_line)
      .def("__eq__", [](const Cdm& a, const Cdm& b) { return a == b; })
      .def("__repr__", [](const Cdm& c) {
        return ReprBuilder("Cdm")
            .field("message_id", c.message_id)
            .field("tca", c.tca)
            .field("object1", c.object1.object_name)
            .field("object2", c.object2.object_name)
            .str();
      });

  m.def("parse_cdm", &parse_cdm, py::arg("text"), py::arg("source_name") = "<string>",
        "Parses a CDM held in a str, KVN or XML. InvalidArgument naming source, line and keyword.");
  m.def("read_cdm_file", &read_cdm_file, py::arg("path"), "Reads and parses a CDM file (IoError if unreadable).");
  m.def("conjunction_from_cdm", &conjunction_from_cdm, py::arg("cdm"),
        "The conjunction in SI units, inertial frame (EME2000/GCRF/ICRF; ITRF velocities made inertial).");
  m.def("read_conjunction", &read_conjunction, py::arg("path"), "read_cdm_file then conjunction_from_cdm.");
  m.def("write_cdm_kvn", &write_cdm_kvn, py::arg("cdm"),
        "A KVN CDM as a str: parse_cdm(write_cdm_kvn(x)) == x. InvalidArgument for what would not read back.");
  m.attr("earth_rotation_rate_radps") = earth_rotation_rate_radps;
  m.def("recompute_relative_state", &recompute_relative_state, py::arg("cdm"),
        "Sets MISS_DISTANCE, RELATIVE_SPEED and the RTN relative state of `cdm` (in place) from its two state "
        "vectors, for writing a predicted message after changing a state.");
}

}  // namespace

void bind_cdm(py::module_& m) { bind_cdm_types(m); }

}  // namespace cavoid::python
