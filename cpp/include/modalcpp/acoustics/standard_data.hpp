#pragma once
/// \file
/// Standard roughness, contact-filter and impact-roughness spectra, shipped with their
/// sources. Wavelengths in m (nominal one-third-octave labels), levels in dB (re 1 um for
/// roughness, a filter gain in dB for the contact filter).
#include <Eigen/Core>
#include <string>

namespace modalcpp::acoustics {

/// A tabulated spectrum against wavelength.
struct WavelengthTable {
  Eigen::VectorXd wavelength;  ///< m, nominal band labels, longest first
  Eigen::VectorXd level_db;    ///< dB (re 1 um, or a gain for a contact filter)
  std::string source;          ///< the publication and table
};

/// ISO 3095:2013 (Railway applications, acoustics, measurement of noise emitted by
/// railbound vehicles), the rail roughness limit spectrum of its Figure 2, 400 mm to
/// 3.15 mm (22 bands), dB re 1 um. The same values are EN 15610:2009 Annex B's "2007
/// TSI" limit and CNOSSOS-EU's rail roughness class E over those wavelengths.
WavelengthTable iso3095_limit();

/// CNOSSOS-EU rail roughness L_r,TR (Commission Directive (EU) 2015/996, Annex II,
/// Appendix G, the second table under G-1, as replaced by Commission Delegated Directive
/// (EU) 2021/1226 Annex point (20)(a)): class 'E' ("EN ISO 3095:2013", well maintained and
/// very smooth) or 'M' (normally maintained), 2000 mm to 0.8 mm (35 bands).
/// InvalidArgument naming class otherwise.
WavelengthTable cnossos_rail_roughness(char roughness_class);

/// CNOSSOS-EU wheel roughness L_r,VEH (the first table under G-1 of Directive (EU)
/// 2015/996 Annex II Appendix G, as re-issued by the corrigendum OJ L 5, 10.1.2018):
/// brake "cast_iron", "composite" (composite or sinter tread brake) or "disc" (non-tread
/// braked), on that table's grid, 1000 mm to 0.8 mm (32 bands, with its 120, 12 and 3.2 mm
/// labels). InvalidArgument naming brake otherwise.
WavelengthTable cnossos_wheel_roughness(const std::string& brake);

/// CNOSSOS-EU contact filter A_3 (Table G-2 of Directive (EU) 2015/996 Annex II Appendix G
/// as replaced by (EU) 2021/1226 Annex point (20)(b)), in dB, 2000 mm to 0.8 mm, for the
/// tabulated (wheel load, wheel diameter) pairs: (50 kN, 360 mm), (50 kN, 680 mm),
/// (25 kN, 920 mm), (50 kN, 920 mm), (100 kN, 920 mm). load in N, wheel_diameter in m, each
/// within 1e-6 relative of a tabulated pair (the Directive does not interpolate);
/// InvalidArgument naming load or wheel_diameter otherwise, listing the pairs.
WavelengthTable cnossos_contact_filter(double wheel_diameter, double load);

/// CNOSSOS-EU impact roughness L_R,IMPACT (Table G-4 of Directive (EU) 2015/996 Annex II
/// Appendix G as replaced by (EU) 2021/1226 Annex point (20)(e): one switch, joint or
/// crossing per 100 m), scaled to `joints_per_100m` joints by Annex II 2.3.2's
/// L_R,IMPACT + 10 log10(n_l / 0.01) (n_l joints per m). joints_per_100m > 0.
WavelengthTable cnossos_impact_roughness(double joints_per_100m = 1.0);

}  // namespace modalcpp::acoustics
