// The standard spectra of standard_data.hpp, transcribed with their sources. Each table
// is checked in the tests against a second, independent transcription (tests/
// test_acoustics_data.py).
#include "modalcpp/acoustics/standard_data.hpp"

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "modalcpp/core/validation.hpp"

namespace modalcpp::acoustics {

namespace {
// Directive (EU) 2021/1226 grid of Tables G-1b, G-2 and G-4 (mm): 2000 .. 0.8.
const std::vector<double> kGrid35 = {2000, 1600, 1250, 1000, 800, 630, 500, 400, 315,
                                     250,  200,  160,  125,  100, 80,  63,  50,  40,
                                     31.5, 25,   20,   16,   12.5, 10, 8,   6.3, 5,
                                     4,    3.15, 2.5,  2,    1.6,  1.25, 1, 0.8};
// The first table under G-1 (wheel roughness): 1000 .. 0.8 mm with 120, 12 and 3.2 mm.
const std::vector<double> kGridWheel = {1000, 800, 630, 500, 400, 315, 250, 200, 160, 120, 100,
                                        80,   63,  50,  40,  31.5, 25, 20, 16,  12,  10,  8,
                                        6.3,  5,   4,   3.2, 2.5, 2,   1.6, 1.2, 1,   0.8};

WavelengthTable make(const std::vector<double>& grid_mm, std::initializer_list<double> db,
                     std::size_t first, const std::string& source) {
  WavelengthTable t;
  const std::vector<double> v(db);
  t.wavelength.resize(static_cast<Eigen::Index>(v.size()));
  t.level_db.resize(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    t.wavelength[static_cast<Eigen::Index>(i)] = grid_mm[first + i] * 1e-3;
    t.level_db[static_cast<Eigen::Index>(i)] = v[i];
  }
  t.source = source;
  return t;
}
}  // namespace

WavelengthTable iso3095_limit() {
  // 400 mm (index 7 of the 35-band grid) to 3.15 mm.
  return make(kGrid35,
              {17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
               -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0},
              7, "ISO 3095:2013, Figure 2 (rail roughness limit spectrum)");
}

WavelengthTable cnossos_rail_roughness(char roughness_class) {
  const std::string src =
      "Commission Directive (EU) 2015/996, Annex II, Appendix G, rail roughness (second "
      "table under G-1) as replaced by Commission Delegated Directive (EU) 2021/1226, class ";
  if (roughness_class == 'E')
    return make(kGrid35,
                {17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 15.0, 13.0, 11.0, 9.0,
                 7.0,  4.9,  2.9,  0.9,  -1.1, -3.2, -5.0, -5.6, -6.2, -6.8, -7.4, -8.0,
                 -8.6, -9.2, -9.8, -10.4, -11.0, -11.6, -12.2, -12.8, -13.4, -14.0, -14.0},
                0, src + "E (EN ISO 3095:2013)");
  if (roughness_class == 'M')
    return make(kGrid35,
                {35.0,  31.0, 28.0, 25.0,  23.0,  20.0,  17.0,  13.5,  10.5,  9.0,   6.5,   5.5,
                 5.0,   3.5,  2.0,  0.1,   -0.2,  -0.3,  -0.8,  -3.0,  -5.0,  -7.0,  -8.0,  -9.0,
                 -10.0, -12.0, -13.0, -14.0, -15.0, -16.0, -17.0, -18.0, -19.0, -19.0, -19.0},
                0, src + "M (normally maintained)");
  std::ostringstream s;
  s << "must be 'E' (EN ISO 3095:2013) or 'M' (normally maintained), got '" << roughness_class
    << "'";
  check::fail("roughness_class", s.str());
}

WavelengthTable cnossos_wheel_roughness(const std::string& brake) {
  const std::string src =
      "Commission Directive (EU) 2015/996, Annex II, Appendix G, wheel roughness (first table "
      "under G-1, corrigendum OJ L 5, 10.1.2018), ";
  if (brake == "cast_iron")
    return make(kGridWheel,
                {2.2,  2.2,  2.2,  2.2,  2.2, 2.2, 2.2, 2.2, 2.4, 0.6, 2.6,
                 5.8,  8.8,  11.1, 11.0, 9.8, 7.5, 5.1, 3.0, 1.3, 0.2, -0.7,
                 -1.2, -1.0, 0.3,  0.2,  1.3, 3.1, 3.1, 3.1, 3.1, 3.1},
                0, src + "cast-iron tread brakes");
  if (brake == "composite")
    return make(kGridWheel,
                {-4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0,
                 -4.3, -4.6, -4.9, -5.2, -6.3, -6.8, -7.2, -7.3, -7.3, -7.1, -6.9,
                 -6.7, -6.0, -3.7, -2.4, -2.6, -2.5, -2.5, -2.5, -2.5, -2.5},
                0, src + "composite or sinter tread brakes");
  if (brake == "disc")
    return make(kGridWheel,
                {-5.9, -5.9, -5.9,  -5.9,  -5.9,  -5.9,  2.3,   2.8,  2.6,  1.2,  2.1,
                 0.9,  -0.3, -1.6,  -2.9,  -4.9,  -7.0,  -8.6,  -9.3, -9.5, -10.1, -10.3,
                 -10.3, -10.8, -10.9, -9.5, -9.5,  -9.5,  -9.5,  -9.5, -9.5, -9.5},
                0, src + "non-tread braked (disc, drum or magnetic)");
  check::fail("brake", "must be 'cast_iron', 'composite' or 'disc', got '" + brake + "'");
}

WavelengthTable cnossos_contact_filter(double wheel_diameter, double load) {
  check::positive("wheel_diameter", wheel_diameter);
  check::positive("load", load);
  const std::string src =
      "Commission Directive (EU) 2015/996, Annex II, Appendix G, Table G-2 (contact filter "
      "A3) as replaced by Commission Delegated Directive (EU) 2021/1226, ";
  auto is = [](double a, double b) { return std::abs(a - b) <= 1e-6 * b; };
  const double d = wheel_diameter, w = load;
  // 11 zeros (2000 .. 200 mm) precede each column.
  auto column = [&](std::initializer_list<double> tail, const std::string& what) {
    std::vector<double> v(11, 0.0);
    v.insert(v.end(), tail);
    WavelengthTable t;
    t.wavelength.resize(35);
    t.level_db.resize(35);
    for (int i = 0; i < 35; ++i) {
      t.wavelength[i] = kGrid35[static_cast<std::size_t>(i)] * 1e-3;
      t.level_db[i] = v[static_cast<std::size_t>(i)];
    }
    t.source = src + what;
    return t;
  };
  if (is(w, 50e3) && is(d, 0.36))
    return column({0.0, 0.0, 0.0, -0.1, -0.2, -0.3, -0.6, -1.0, -1.8, -3.2, -5.4, -8.7, -12.2,
                   -16.7, -17.7, -17.8, -20.7, -22.1, -22.8, -24.0, -24.5, -24.7, -27.0, -27.8},
                  "wheel load 50 kN, wheel diameter 360 mm");
  if (is(w, 50e3) && is(d, 0.68))
    return column({0.0, 0.0, -0.1, -0.2, -0.3, -0.7, -1.2, -2.0, -4.1, -6.0, -9.2, -13.8, -17.2,
                   -17.7, -18.6, -21.5, -22.3, -23.1, -24.4, -24.5, -25.0, -28.0, -28.8, -29.6},
                  "wheel load 50 kN, wheel diameter 680 mm");
  if (is(w, 50e3) && is(d, 0.92))
    return column({0.0, -0.1, -0.1, -0.3, -0.6, -1.1, -1.3, -3.5, -5.3, -8.0, -12.0, -16.8,
                   -17.7, -18.0, -21.5, -21.8, -22.8, -24.0, -24.5, -25.0, -27.3, -28.1, -28.9,
                   -29.7},
                  "wheel load 50 kN, wheel diameter 920 mm");
  if (is(w, 25e3) && is(d, 0.92))
    return column({0.0, 0.0, 0.0, -0.1, -0.3, -0.5, -1.1, -1.8, -3.3, -5.3, -7.9, -12.8, -16.8,
                   -17.7, -18.2, -20.5, -22.0, -22.8, -24.2, -24.5, -25.0, -27.4, -28.2, -29.0},
                  "wheel load 25 kN, wheel diameter 920 mm");
  if (is(w, 100e3) && is(d, 0.92))
    return column({-0.1, -0.2, -0.3, -0.6, -1.0, -1.8, -3.2, -5.4, -8.7, -12.2, -16.7, -17.7,
                   -17.8, -20.7, -22.1, -22.8, -24.0, -24.5, -24.7, -27.0, -27.8, -28.6, -29.4,
                   -30.2},
                  "wheel load 100 kN, wheel diameter 920 mm");
  std::ostringstream s;
  s << "no Table G-2 column for a wheel load of " << load << " N and a wheel diameter of "
    << wheel_diameter
    << " m; the tabulated pairs (load N, diameter m) are (50e3, 0.36), (50e3, 0.68), "
       "(25e3, 0.92), (50e3, 0.92), (100e3, 0.92)";
  check::fail("load", s.str());
}

WavelengthTable cnossos_impact_roughness(double joints_per_100m) {
  check::positive("joints_per_100m", joints_per_100m);
  WavelengthTable t = make(
      kGrid35,
      {22.0,  22.0,  22.0,  22.0,  22.0,  20.0,  16.0,  15.0,  14.0,  15.0,  14.0,  12.0,
       11.0,  10.0,  9.0,   8.0,   6.0,   3.0,   2.0,   -3.0,  -8.0,  -13.0, -17.0, -19.0,
       -22.0, -25.0, -26.0, -32.0, -35.0, -40.0, -43.0, -45.0, -47.0, -49.0, -50.0},
      0,
      "Commission Directive (EU) 2015/996, Annex II, Appendix G, Table G-4 (impact roughness, "
      "one joint per 100 m) as replaced by Commission Delegated Directive (EU) 2021/1226, "
      "scaled by 10 log10(n_l / 0.01) (Annex II 2.3.2)");
  t.level_db.array() += 10.0 * std::log10(joints_per_100m);
  return t;
}

}  // namespace modalcpp::acoustics
