#pragma once
// modalcpp track module: tracks seen from the contact point: lumped, two-layer and
// equivalent (rational) tracks and their fit, infinite rail receptances, the Timoshenko
// rail element, the discretely supported rail and its moving modal track, track decay rates.
#include "modalcpp/track/decay_rate.hpp"
#include "modalcpp/track/discrete_support_track.hpp"
#include "modalcpp/track/equivalent_track.hpp"
#include "modalcpp/track/lumped_track.hpp"
#include "modalcpp/track/modal_track.hpp"
#include "modalcpp/track/rail_beam.hpp"
#include "modalcpp/track/state_space.hpp"
#include "modalcpp/track/timoshenko_beam.hpp"
#include "modalcpp/track/two_layer_track.hpp"
