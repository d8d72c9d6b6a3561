#pragma once
// kicklab::core's names for the one Result type (kicklab/base/result.h).

#include "kicklab/base/result.h"

namespace kicklab::core {

using base::Error;
using base::Ok;
using base::Result;
using base::Status;

}  // namespace kicklab::core
