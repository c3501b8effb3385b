#pragma once
// modalcpp excitation module: excitations: the relative displacement r(x) of rail
// profiles, joints, wheel flats and roughness (wheel-centre envelopes), and trajectories.
#include "modalcpp/excitation/excitation.hpp"
