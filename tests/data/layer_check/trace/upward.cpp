// A fixture for the layer check (tests/CMakeLists.txt): trace/ including render/ runs up a layer.
#include "core/math.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "trace/integrator.h"
