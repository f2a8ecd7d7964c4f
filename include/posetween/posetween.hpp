#pragma once
/// \file posetween.hpp
/// The umbrella header: everything posetween offers.

#include <posetween/version.hpp>
#include <posetween/types.hpp>
#include <posetween/quat.hpp>
#include <posetween/rigid.hpp>
#include <posetween/slerp.hpp>
#include <posetween/interpolate.hpp>
#include <posetween/ease.hpp>
#include <posetween/path.hpp>
#include <posetween/fit.hpp>
