#pragma once
// modalcpp excitation module: excitations: the relative displacement r(x) of rail
// profiles, joints, wheel flats and roughness (wheel-centre envelopes), and trajectories;
// random rail roughness profiles of a given band spectrum.
#include "modalcpp/excitation/excitation.hpp"
#include "modalcpp/excitation/roughness.hpp"
