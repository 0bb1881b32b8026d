// Names of the wavefront's variants and its log lines (wavefront_renderer.h).
#include <algorithm>
#include <cstdio>
#include <string>

#include "shaders/shared/gpu_types.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"

namespace aperture {

bool ParseCompaction(const std::string& name, uint32_t* compaction) {
    const auto c = FindChoice(kCompactionChoices, name);
    if (c)
        *compaction = *c;
    return c.has_value();
}

bool ParseMaterialSort(const std::string& name, uint32_t* sort) {
    const auto m = FindChoice(kMaterialSortChoices, name);
    if (m)
        *sort = *m;
    return m.has_value();
}

const char* MaterialSortName(uint32_t sort) {
    return ChoiceName(kMaterialSortChoices, sort);
}

const char* MaterialBinName(uint32_t bin) {
    static const char* const names[gpu::kWfSortBins] = {"miss",  "emitter", "medium", "diffuse",
                                                        "phong", "mirror",  "glass",  "mixed"};
    return bin < gpu::kWfSortBins ? names[bin] : "?";
}

const char* CompactionName(uint32_t compaction) {
    return ChoiceName(kCompactionChoices, compaction);
}

std::string DescribeWavefrontStats(uint32_t compaction, const RenderStats& stats) {
    std::string line = "wavefront, ";
    line += CompactionName(compaction);
    line += " compaction: ";
    char buf[96];
    if (stats.gpuSeconds <= 0.0) {
        line += "no GPU timestamps";
    } else {
        std::snprintf(buf, sizeof buf, "GPU %.3f s", stats.gpuSeconds);
        line += buf;
        for (const auto& [name, seconds] : stats.stageSeconds) {
            if (name == std::string("sort") && seconds == 0.0)
                continue;  // no material sort
            std::snprintf(buf, sizeof buf, ", %s %.1f%%", name.c_str(),
                          100.0 * seconds / stats.gpuSeconds);
            line += buf;
        }
    }
    line += "; paths per iteration:";
    for (size_t i = 0; i < std::min<size_t>(stats.pathsPerIteration.size(), 12); ++i) {
        line += ' ';
        line += std::to_string(stats.pathsPerIteration[i]);
    }
    if (stats.pathsPerIteration.size() > 12)
        line += " ...";
    return line;
}

std::string DescribeBinTotals(const std::array<uint64_t, 8>& totals) {
    uint64_t all = 0;
    for (uint64_t t : totals)
        all += t;
    std::string line = "material sort: path vertices per bin:";
    char buf[64];
    for (uint32_t b = 0; b < totals.size(); ++b) {
        if (totals[b] == 0)
            continue;
        std::snprintf(buf, sizeof buf, " %s %.1f%%", MaterialBinName(b),
                      100.0 * double(totals[b]) / double(all));
        line += buf;
    }
    return line;
}

}  // namespace aperture
