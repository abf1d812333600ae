// How long computations tell a caller where they are, for progress displays.
#pragma once

#include <functional>
#include <string>

namespace ergc {

//! Called on the calling thread with the name of each step of a computation
//! as it starts ("building the Reeb graph"). Empty: nothing is reported.
using StageCallback = std::function<void(const std::string& stage)>;

}  // namespace ergc
