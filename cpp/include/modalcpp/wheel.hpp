#pragma once
// modalcpp wheel module: the wheel: a modal wheel (the paper's representative one, or
// modes solved from an FE model) and an FE wheel given by its sparse mass and stiffness
// matrices.
#include "modalcpp/wheel/fe_wheel.hpp"
#include "modalcpp/wheel/modal_wheel.hpp"
