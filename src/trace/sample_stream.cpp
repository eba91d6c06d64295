#include "trace/sample_stream.h"

#include "core/error.h"

namespace glint {

SamplerKind parse_sampler(const std::string& name, const std::string& file,
                          const std::string& place) {
    if (name == "sobol") return SamplerKind::kSobol;
    if (name == "independent") return SamplerKind::kIndependent;
    throw InputError(file, place, "unknown sampler '" + name + "' (sobol, independent)");
}

}  // namespace glint
