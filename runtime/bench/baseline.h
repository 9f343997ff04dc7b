#pragma once
// Tether's step against a plain hand-written loop of the identical reference
// cloth, measured in the same process with their chunks interleaved (so the
// machine's noise falls on both), and the cost per projection of each solver
// path on that cloth at equal iterations.
#include "cli/json_writer.h"
#include "plugins/plugin_catalog.h"

#include <string>
#include <vector>

namespace tether::bench {

struct SolverPath {
    std::string name;  // "gauss_seidel exact", "coloured x2", ...
    double ms_per_step, ns_per_projection, rms_stretch;
};

struct BaselineReport {
    int n, iterations, steps;
    double plain_ms_per_step, tether_ms_per_step, ratio;  // ratio = tether / plain
    double plain_rms_stretch, tether_rms_stretch;
    std::vector<SolverPath> paths;
    std::string failure;
};

BaselineReport measure_baseline(PluginCatalog &catalog, bool quick);
void print_baseline(const BaselineReport &r);
void baseline_json(const BaselineReport &r, cli::JsonWriter &j);

}  // namespace tether::bench
