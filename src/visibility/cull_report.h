#pragma once

#include <string>
#include <vector>

#include "visibility/culler.h"

namespace glint {

// A frame's culling statistics as a few human-readable lines.
std::string format_cull_stats(const CullStats& stats);

// Every frame's statistics as a JSON array of objects, one per frame; throws InputError naming
// the file when it cannot be written.
void write_cull_stats_json(const std::string& path, const std::vector<CullStats>& frames);

}  // namespace glint
