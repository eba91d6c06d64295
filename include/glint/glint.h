#pragma once

// glint's public API: scenes (glint/scene.h), renders (glint/render.h), images
// (glint/image.h), errors (glint/error.h) and the version (glint/version.h). docs/api.md has the
// guide and an example.
#include "glint/error.h"
#include "glint/image.h"
#include "glint/render.h"
#include "glint/scene.h"
#include "glint/version.h"
