// Bindings of the acoustics module: bands and levels, standard spectra, contact filters,
// radiation, the linear wheel/rail model, equivalent roughness and sound power.
// Conversion and GIL release only.
#include <sstream>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "doc_acoustics.hpp"
#include "modalcpp/acoustics.hpp"
#include "modalcpp/core/errors.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using Eigen::VectorXd;

namespace modalcpp_bindings {

namespace {
namespace ac = modalcpp::acoustics;

std::optional<ac::ContactFilterModel> filter_from_string(const std::optional<std::string>& s) {
  if (!s) return std::nullopt;
  if (*s == "remington") return ac::ContactFilterModel::remington;
  if (*s == "ford_thompson") return ac::ContactFilterModel::ford_thompson;
  throw modalcpp::InvalidArgument("model: must be 'remington' or 'ford_thompson', got '" + *s +
                                  "'");
}

ac::RadiationOptions radiation(double density, double speed_of_sound, double rail_perimeter,
                               double wheel_radius, double tyre_width,
                               const Eigen::VectorXi& nodal_diameters,
                               const modalcpp::RailProperties& rail,
                               const modalcpp::SupportProperties& support,
                               const std::string& theory, const VectorXd& decay_rate) {
  ac::RadiationOptions r;
  r.air.density = density;
  r.air.speed_of_sound = speed_of_sound;
  r.rail_perimeter = rail_perimeter;
  r.wheel_radius = wheel_radius;
  r.tyre_width = tyre_width;
  r.nodal_diameters = nodal_diameters;
  r.rail = rail;
  r.support = support;
  if (theory == "euler_bernoulli") r.theory = modalcpp::BeamTheory::euler_bernoulli;
  else if (theory == "timoshenko") r.theory = modalcpp::BeamTheory::timoshenko;
  else throw modalcpp::InvalidArgument("theory: must be 'euler_bernoulli' or 'timoshenko', got '" +
                                       theory + "'");
  r.decay_rate_db_per_m = decay_rate;
  return r;
}

ac::ImpactSpectrumOptions spectrum_options(double per_length, double start_time, bool accept) {
  ac::ImpactSpectrumOptions o;
  o.per_length = per_length;
  o.start_time = start_time;
  o.accept_loss_of_contact = accept;
  return o;
}
}  // namespace

void register_acoustics(py::module_& m) {
  py::class_<ac::Bands>(m, "Bands", doc_acoustics::Bands_class)
      .def_readonly("index", &ac::Bands::index, doc_acoustics::Bands_index)
      .def_readonly("centre_hz", &ac::Bands::centre, doc_acoustics::Bands_centre_hz)
      .def_readonly("lower_hz", &ac::Bands::lower, doc_acoustics::Bands_lower_hz)
      .def_readonly("upper_hz", &ac::Bands::upper, doc_acoustics::Bands_upper_hz)
      .def_readonly("nominal_hz", &ac::Bands::nominal, doc_acoustics::Bands_nominal_hz)
      .def_readonly("fraction", &ac::Bands::fraction, doc_acoustics::Bands_fraction)
      .def_property_readonly("size", &ac::Bands::size, doc_acoustics::Bands_size)
      .def("__repr__",
           [](const ac::Bands& b) {
             std::ostringstream os;
             os << "Bands(";
             if (b.fraction == 1) os << "octave, "; else os << "1/" << b.fraction << " octave, ";
             os << b.size() << " bands";
             if (b.size() > 0) os << ", " << b.nominal(0) << " to " << b.nominal(b.size() - 1) << " Hz";
             os << ")";
             return os.str();
           })
      .def(py::pickle(
          [](const ac::Bands& b) {
            return py::make_tuple(b.index, b.centre, b.lower, b.upper, b.nominal, b.fraction);
          },
          [](const py::tuple& t) {
            if (t.size() != 6) throw std::runtime_error("Bands: invalid pickle state");
            ac::Bands b;
            b.index = t[0].cast<Eigen::VectorXi>();
            b.centre = t[1].cast<VectorXd>();
            b.lower = t[2].cast<VectorXd>();
            b.upper = t[3].cast<VectorXd>();
            b.nominal = t[4].cast<VectorXd>();
            b.fraction = t[5].cast<int>();
            return b;
          }));
  m.def("third_octave_bands", &ac::third_octave_bands, "f_min_hz"_a, "f_max_hz"_a, doc_acoustics::third_octave_bands);
  m.def("octave_bands", &ac::octave_bands, "f_min_hz"_a, "f_max_hz"_a, doc_acoustics::octave_bands);
  m.def("bands_from_centres", &ac::bands_from_centres, "centres"_a, doc_acoustics::bands_from_centres);
  m.def("nominal_third_octave", &ac::nominal_third_octave, "n"_a, doc_acoustics::nominal_third_octave);
  m.def("a_weighting_db", &ac::a_weighting_db, "f_hz"_a, doc_acoustics::a_weighting_db);
  m.def("band_sum", &ac::band_sum, "f_hz"_a, "power"_a, "bands"_a, doc_acoustics::band_sum);
  m.def("band_mean_squares", &ac::band_mean_squares, "x"_a, "fs_hz"_a, "bands"_a,
        py::call_guard<py::gil_scoped_release>(), doc_acoustics::band_mean_squares);
  m.def(
      "line_spectrum",
      [](const VectorXd& x, double fs) {
        const ac::LineSpectrum s = ac::line_spectrum(x, fs);
        return py::make_tuple(s.frequency, s.mean_square);
      },
      "x"_a, "fs_hz"_a, doc_acoustics::line_spectrum);
  m.def("levels_db", &ac::levels_db, "mean_square"_a, "reference"_a, doc_acoustics::levels_db);

  py::class_<ac::RoughnessSpectrum>(m, "RoughnessSpectrum", doc_acoustics::RoughnessSpectrum_class)
      .def_readonly("wavelength", &ac::RoughnessSpectrum::wavelength, doc_acoustics::RoughnessSpectrum_wavelength)
      .def_readonly("nominal_wavelength", &ac::RoughnessSpectrum::nominal_wavelength, doc_acoustics::RoughnessSpectrum_nominal_wavelength)
      .def_readonly("shortest", &ac::RoughnessSpectrum::shortest, doc_acoustics::RoughnessSpectrum_shortest)
      .def_readonly("longest", &ac::RoughnessSpectrum::longest, doc_acoustics::RoughnessSpectrum_longest)
      .def_readonly("level_db", &ac::RoughnessSpectrum::level_db, doc_acoustics::RoughnessSpectrum_level_db)
      .def(py::pickle(
          [](const ac::RoughnessSpectrum& r) {
            return py::make_tuple(r.wavelength, r.nominal_wavelength, r.shortest, r.longest,
                                  r.level_db);
          },
          [](const py::tuple& t) {
            if (t.size() != 5) throw std::runtime_error("RoughnessSpectrum: invalid pickle state");
            ac::RoughnessSpectrum r;
            r.wavelength = t[0].cast<VectorXd>();
            r.nominal_wavelength = t[1].cast<VectorXd>();
            r.shortest = t[2].cast<VectorXd>();
            r.longest = t[3].cast<VectorXd>();
            r.level_db = t[4].cast<VectorXd>();
            return r;
          }));
  m.def("roughness_levels", &ac::roughness_levels, "x"_a, "z"_a, "wavelengths"_a = VectorXd(),
        py::call_guard<py::gil_scoped_release>(), doc_acoustics::roughness_levels);

  py::class_<ac::WavelengthTable>(m, "WavelengthTable", doc_acoustics::WavelengthTable_class)
      .def_readonly("wavelength", &ac::WavelengthTable::wavelength, doc_acoustics::WavelengthTable_wavelength)
      .def_readonly("level_db", &ac::WavelengthTable::level_db, doc_acoustics::WavelengthTable_level_db)
      .def_readonly("source", &ac::WavelengthTable::source, doc_acoustics::WavelengthTable_source)
      .def(py::pickle(
          [](const ac::WavelengthTable& w) {
            return py::make_tuple(w.wavelength, w.level_db, w.source);
          },
          [](const py::tuple& t) {
            if (t.size() != 3) throw std::runtime_error("WavelengthTable: invalid pickle state");
            ac::WavelengthTable w;
            w.wavelength = t[0].cast<VectorXd>();
            w.level_db = t[1].cast<VectorXd>();
            w.source = t[2].cast<std::string>();
            return w;
          }));
  m.def("iso3095_limit", &ac::iso3095_limit, doc_acoustics::iso3095_limit);
  m.def("cnossos_rail_roughness", &ac::cnossos_rail_roughness, "roughness_class"_a, doc_acoustics::cnossos_rail_roughness);
  m.def("cnossos_wheel_roughness", &ac::cnossos_wheel_roughness, "brake"_a, doc_acoustics::cnossos_wheel_roughness);
  m.def("cnossos_contact_filter", &ac::cnossos_contact_filter, "wheel_diameter"_a, "load"_a, doc_acoustics::cnossos_contact_filter);
  m.def("cnossos_impact_roughness", &ac::cnossos_impact_roughness, "joints_per_100m"_a = 1.0, doc_acoustics::cnossos_impact_roughness);

  m.def(
      "contact_filter_db",
      [](const VectorXd& wavelengths, double a, const std::string& model, bool bands) {
        const ac::ContactFilterModel mdl = *filter_from_string(model);
        return bands ? ac::contact_filter_band_db(wavelengths, a, mdl)
                     : ac::contact_filter_narrowband_db(wavelengths, a, mdl);
      },
      "wavelengths"_a, "a"_a, "model"_a, "bands"_a, doc_acoustics::contact_filter_db);

  m.def("cylinder_radiation_efficiency", &ac::cylinder_radiation_efficiency, "kr"_a, "n"_a, doc_acoustics::cylinder_radiation_efficiency);
  m.def(
      "rail_radiation_ratio",
      [](const VectorXd& f, double perimeter, double density, double c) {
        ac::Air air;
        air.density = density;
        air.speed_of_sound = c;
        return ac::rail_radiation_ratio(f, perimeter, air);
      },
      "f_hz"_a, "perimeter"_a, "density"_a, "speed_of_sound"_a, doc_acoustics::rail_radiation_ratio);

  py::class_<ac::LinearResponse>(m, "LinearResponse", doc_acoustics::LinearResponse_class)
      .def_readonly("frequency_hz", &ac::LinearResponse::frequency, doc_acoustics::LinearResponse_frequency_hz)
      .def_readonly("wheel", &ac::LinearResponse::wheel, doc_acoustics::LinearResponse_wheel)
      .def_readonly("rail", &ac::LinearResponse::rail, doc_acoustics::LinearResponse_rail)
      .def_readonly("contact", &ac::LinearResponse::contact, doc_acoustics::LinearResponse_contact)
      .def_readonly("total", &ac::LinearResponse::total, doc_acoustics::LinearResponse_total)
      .def_readonly("force", &ac::LinearResponse::force, doc_acoustics::LinearResponse_force)
      .def_readonly("wheel_velocity", &ac::LinearResponse::wheel_velocity, doc_acoustics::LinearResponse_wheel_velocity)
      .def_readonly("rail_velocity", &ac::LinearResponse::rail_velocity, doc_acoustics::LinearResponse_rail_velocity)
      .def_readonly("wheel_modes", &ac::LinearResponse::wheel_modes, doc_acoustics::LinearResponse_wheel_modes)
      .def(py::pickle(
          [](const ac::LinearResponse& r) {
            return py::make_tuple(r.frequency, r.wheel, r.rail, r.contact, r.total, r.force,
                                  r.wheel_velocity, r.rail_velocity, r.wheel_modes);
          },
          [](const py::tuple& t) {
            if (t.size() != 9) throw std::runtime_error("LinearResponse: invalid pickle state");
            ac::LinearResponse r;
            r.frequency = t[0].cast<VectorXd>();
            r.wheel = t[1].cast<Eigen::VectorXcd>();
            r.rail = t[2].cast<Eigen::VectorXcd>();
            r.contact = t[3].cast<Eigen::VectorXcd>();
            r.total = t[4].cast<Eigen::VectorXcd>();
            r.force = t[5].cast<Eigen::VectorXcd>();
            r.wheel_velocity = t[6].cast<Eigen::VectorXcd>();
            r.rail_velocity = t[7].cast<Eigen::VectorXcd>();
            r.wheel_modes = t[8].cast<Eigen::MatrixXcd>();
            return r;
          }));
  m.def("linear_response", &ac::linear_response, "model"_a, "f_hz"_a,
        py::call_guard<py::gil_scoped_release>(), doc_acoustics::linear_response);
  m.def(
      "equivalent_roughness",
      [](const modalcpp::ImpactModel& model, const modalcpp::ImpactResult& result,
         double per_length, double start_time, bool accept) {
        py::gil_scoped_release release;
        return ac::equivalent_roughness(model, result,
                                        spectrum_options(per_length, start_time, accept));
      },
      "model"_a, "result"_a, "per_length"_a, "start_time"_a, "accept_loss_of_contact"_a, doc_acoustics::equivalent_roughness);

  py::class_<ac::SoundPower>(m, "SoundPower", doc_acoustics::SoundPower_class)
      .def_readonly("bands", &ac::SoundPower::bands, doc_acoustics::SoundPower_bands)
      .def_readonly("rail", &ac::SoundPower::rail, doc_acoustics::SoundPower_rail)
      .def_readonly("wheel", &ac::SoundPower::wheel, doc_acoustics::SoundPower_wheel)
      .def_readonly("rail_db", &ac::SoundPower::rail_db, doc_acoustics::SoundPower_rail_db)
      .def_readonly("wheel_db", &ac::SoundPower::wheel_db, doc_acoustics::SoundPower_wheel_db)
      .def_readonly("total_db", &ac::SoundPower::total_db, doc_acoustics::SoundPower_total_db)
      .def_readonly("rail_total_dba", &ac::SoundPower::rail_total_dba, doc_acoustics::SoundPower_rail_total_dba)
      .def_readonly("wheel_total_dba", &ac::SoundPower::wheel_total_dba, doc_acoustics::SoundPower_wheel_total_dba)
      .def_readonly("total_dba", &ac::SoundPower::total_dba, doc_acoustics::SoundPower_total_dba)
      .def_readonly("force_db", &ac::SoundPower::force_db, doc_acoustics::SoundPower_force_db)
      .def_readonly("rail_velocity_db", &ac::SoundPower::rail_velocity_db, doc_acoustics::SoundPower_rail_velocity_db)
      .def(py::pickle(
          [](const ac::SoundPower& s) {
            return py::make_tuple(py::cast(s.bands), s.rail, s.wheel, s.rail_db, s.wheel_db,
                                  s.total_db, s.rail_total_dba, s.wheel_total_dba, s.total_dba,
                                  s.force_db, s.rail_velocity_db);
          },
          [](const py::tuple& t) {
            if (t.size() != 11) throw std::runtime_error("SoundPower: invalid pickle state");
            ac::SoundPower s;
            s.bands = t[0].cast<ac::Bands>();
            s.rail = t[1].cast<VectorXd>();
            s.wheel = t[2].cast<VectorXd>();
            s.rail_db = t[3].cast<VectorXd>();
            s.wheel_db = t[4].cast<VectorXd>();
            s.total_db = t[5].cast<VectorXd>();
            s.rail_total_dba = t[6].cast<double>();
            s.wheel_total_dba = t[7].cast<double>();
            s.total_dba = t[8].cast<double>();
            s.force_db = t[9].cast<VectorXd>();
            s.rail_velocity_db = t[10].cast<VectorXd>();
            return s;
          }));
  m.def(
      "rolling_noise",
      [](const modalcpp::ImpactModel& model, const VectorXd& wavelengths, const VectorXd& levels,
         const ac::Bands& bands, double density, double c, double rail_perimeter,
         double wheel_radius, double tyre_width, const Eigen::VectorXi& nodal_diameters,
         const modalcpp::RailProperties& rail, const modalcpp::SupportProperties& support,
         const std::string& theory, const VectorXd& decay_rate,
         const std::optional<std::string>& filter, double filter_a) {
        const ac::RadiationOptions r = radiation(density, c, rail_perimeter, wheel_radius,
                                                 tyre_width, nodal_diameters, rail, support,
                                                 theory, decay_rate);
        const std::optional<ac::ContactFilterModel> f = filter_from_string(filter);
        py::gil_scoped_release release;
        return ac::rolling_noise(model, wavelengths, levels, bands, r, f ? &*f : nullptr,
                                 filter_a);
      },
      "model"_a, "wavelengths"_a, "levels_db"_a, "bands"_a, "density"_a, "speed_of_sound"_a,
      "rail_perimeter"_a, "wheel_radius"_a, "tyre_width"_a, "nodal_diameters"_a, "rail"_a,
      "support"_a, "theory"_a, "decay_rate_db_per_m"_a, "contact_filter"_a, "filter_a"_a, doc_acoustics::rolling_noise);
  m.def(
      "impact_noise",
      [](const modalcpp::ImpactModel& model, const modalcpp::ImpactResult& result,
         const ac::Bands& bands, double density, double c, double rail_perimeter,
         double wheel_radius, double tyre_width, const Eigen::VectorXi& nodal_diameters,
         const modalcpp::RailProperties& rail, const modalcpp::SupportProperties& support,
         const std::string& theory, const VectorXd& decay_rate, double per_length,
         double start_time, bool accept) {
        const ac::RadiationOptions r = radiation(density, c, rail_perimeter, wheel_radius,
                                                 tyre_width, nodal_diameters, rail, support,
                                                 theory, decay_rate);
        py::gil_scoped_release release;
        return ac::impact_noise(model, result, bands, r,
                                spectrum_options(per_length, start_time, accept));
      },
      "model"_a, "result"_a, "bands"_a, "density"_a, "speed_of_sound"_a, "rail_perimeter"_a,
      "wheel_radius"_a, "tyre_width"_a, "nodal_diameters"_a, "rail"_a, "support"_a, "theory"_a,
      "decay_rate_db_per_m"_a, "per_length"_a, "start_time"_a, "accept_loss_of_contact"_a, doc_acoustics::impact_noise);
}

}  // namespace modalcpp_bindings
