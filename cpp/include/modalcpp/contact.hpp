#pragma once
// modalcpp contact module: the wheel/rail contact: the Hertz law with loss of contact.
#include "modalcpp/contact/hertz_contact.hpp"
