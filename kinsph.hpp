#pragma once
// Umbrella header for users of the installed package: #include <kinsph.hpp>.
#include "core/core.hpp"
