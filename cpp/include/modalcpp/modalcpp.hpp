#pragma once
// modalcpp: modal superposition with the paper's initial-condition transform, and a
// wheel/rail impact engine built on it. This umbrella header includes the public API.
#include "modalcpp/accuracy.hpp"
#include "modalcpp/errors.hpp"
#include "modalcpp/examples.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/hertz_contact.hpp"
#include "modalcpp/impact_model.hpp"
#include "modalcpp/impact_result.hpp"
#include "modalcpp/initial_conditions.hpp"
#include "modalcpp/modal_response.hpp"
#include "modalcpp/modal_wheel.hpp"
#include "modalcpp/modes.hpp"
#include "modalcpp/rail_beam.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/validation.hpp"
#include "modalcpp/version.hpp"
