#pragma once
// modalcpp: modal superposition with the paper's initial-condition transform, and a
// wheel/rail impact engine built on it. This umbrella header includes every module; each
// module header (modalcpp/<module>.hpp) includes the headers of its folder.
#include "modalcpp/accuracy.hpp"
#include "modalcpp/acoustics.hpp"
#include "modalcpp/contact.hpp"
#include "modalcpp/core.hpp"
#include "modalcpp/excitation.hpp"
#include "modalcpp/impact.hpp"
#include "modalcpp/integrate.hpp"
#include "modalcpp/io.hpp"
#include "modalcpp/modal.hpp"
#include "modalcpp/track.hpp"
#include "modalcpp/wheel.hpp"
