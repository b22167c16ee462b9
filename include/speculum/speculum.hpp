// libspeculum: real-time reflections. Everything an embedding program needs.
#pragma once

#include "speculum/context.hpp"
#include "speculum/error.hpp"
#include "speculum/geometry.hpp"
#include "speculum/image.hpp"
#include "speculum/options.hpp"
#include "speculum/renderer.hpp"
#include "speculum/scene.hpp"
#include "speculum/model_scene.hpp"
#include "speculum/scene_loader.hpp"
#include "speculum/shapes.hpp"
#include "speculum/trace.hpp"
#include "speculum/compare.hpp"
