// Built-in shapes and the mirror plane fit, for the loader: now public in speculum/shapes.hpp.
#pragma once

#include "speculum/shapes.hpp"
