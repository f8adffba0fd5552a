// Fixture for the include-boundary check: every kind of include the controllers may use.
#pragma once
#include <vector>
#  include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "cartpole/core/signals.h"
#include "cartpole/core/error.h"
