#pragma once
// The vehicle module: a vertical rail vehicle above its wheels (Vehicle) and its model on
// a moving modal track (VehicleModel).
#include "modalcpp/vehicle/vehicle.hpp"
#include "modalcpp/vehicle/vehicle_model.hpp"
