#pragma once
// modalcpp contact module: the wheel/rail contact: the Hertz law with loss of contact, the
// Hertz contact ellipse from the radii and the load.
#include "modalcpp/contact/hertz_contact.hpp"
#include "modalcpp/contact/hertz_patch.hpp"
