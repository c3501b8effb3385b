#pragma once
// modalcpp acoustics module: from impact to noise. IEC 61260-1 bands and band levels,
// the A-weighting, roughness levels (EN 15610), standard spectra (ISO 3095, CNOSSOS-EU),
// contact filters, radiation efficiencies, the linear wheel/rail model, the equivalent
// roughness of an impact and the sound power of rail and wheel.
#include "modalcpp/acoustics/bands.hpp"
#include "modalcpp/acoustics/contact_filter.hpp"
#include "modalcpp/acoustics/radiation.hpp"
#include "modalcpp/acoustics/roughness_levels.hpp"
#include "modalcpp/acoustics/standard_data.hpp"
#include "modalcpp/acoustics/wheel_rail_noise.hpp"
