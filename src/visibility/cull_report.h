#pragma once

#include <string>
#include <vector>

#include "visibility/culler.h"

namespace glint {

// A frame's culling statistics as a few human-readable lines.
std::string format_cull_stats(const CullStats& stats);

// Every frame's statistics as a JSON array of objects, one per frame, numbered 0, 1, … or by
// `frame_numbers`; throws InputError naming the file when it cannot be written.
void write_cull_stats_json(const std::string& path, const std::vector<CullStats>& frames,
                           const std::vector<int>& frame_numbers = {});

}  // namespace glint
