#include "cli/recorder.h"

#include "cli/json_writer.h"

#include <algorithm>
#include <cstdio>

namespace tether::cli {

namespace {

bool is_jsonl(const std::string &file) { return file.ends_with(".jsonl"); }

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);  // round-trips a float position
    return buf;
}

}  // namespace

std::vector<Option> record_options(RecordOptions *o) {
    return {
        {"--record", "FILE", "write quantities per step to FILE.csv or FILE.jsonl",
         [o](const std::string &v, std::string *why) {
             if (!v.ends_with(".csv") && !is_jsonl(v)) return *why = "expected a file name ending in .csv or .jsonl", false;
             return o->file = v, true;
         }},
        {"--record-particles", "LIST", "also record these particles' positions: 1,5,9 or 1-4 (1-based)",
         [o](const std::string &v, std::string *why) { return parse_particle_list(v, &o->particles, why); }},
        {"--record-every", "N", "record every N-th step (default 1)",
         [o](const std::string &v, std::string *why) {
             return parse_whole(v, 1, 1LL << 40, &o->every) || (*why = "expected a whole number >= 1", false);
         }},
    };
}

bool parse_particle_list(const std::string &text, std::vector<uint32_t> *out, std::string *error) {
    out->clear();
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        const size_t dash = item.find('-', 1);
        long long first = 0, last = 0;
        const bool ok = dash == std::string::npos
                            ? parse_whole(item, 1, UINT32_MAX, &first) && (last = first, true)
                            : parse_whole(item.substr(0, dash), 1, UINT32_MAX, &first) &&
                                  parse_whole(item.substr(dash + 1), first, first + 1000000, &last);
        if (!ok)
            return *error = "'" + item + "': expected particle numbers from 1, like 1,5,9 or 1-4 (ranges up to 1000000 long)",
                   false;
        for (long long i = first; i <= last; ++i) out->push_back(uint32_t(i));
        start = comma + 1;
    }
    return true;
}

bool Recorder::open(const RecordOptions &options, World &world, std::string *error) {
    const uint32_t count = world.particles().size();
    for (const uint32_t p : options.particles)
        if (p > count)
            return *error = "--record-particles: particle " + std::to_string(p) + " is out of range (the scene has " +
                            std::to_string(count) + " particles)",
                   false;
    out_.open(options.file);
    if (!out_) return *error = "--record " + options.file + ": cannot write this file", false;
    options_ = options;
    jsonl_ = is_jsonl(options.file);
    columns_ = {"step", "time", "kinetic_energy", "potential_energy", "energy", "max_stretch", "rms_stretch",
                "contacts", "max_penetration"};
    for (const uint32_t p : options.particles)
        for (const char *axis : {"_x", "_y", "_z"}) columns_.push_back("p" + std::to_string(p) + axis);
    if (!jsonl_) {
        for (size_t c = 0; c < columns_.size(); ++c) out_ << (c ? "," : "") << columns_[c];
        out_ << "\n";
    }
    start_ = world.steps();
    row(world);
    return true;
}

void Recorder::stepped(World &world) {
    if ((world.steps() - start_) % uint64_t(options_.every) == 0) row(world);
}

bool Recorder::close(World &world, std::string *error) {
    if (last_ != world.steps()) row(world);
    out_.close();
    if (!out_) return *error = "--record " + options_.file + ": writing failed", false;
    return true;
}

void Recorder::row(World &world) {
    const Stats s = world.stats();
    const Particles &p = world.particles();
    std::vector<double> values = {double(s.steps), double(s.steps) * world.settings().dt, s.kinetic_energy,
                                  s.potential_energy, s.kinetic_energy + s.potential_energy, s.max_stretch,
                                  s.rms_stretch, double(s.contacts), s.max_penetration};
    for (const uint32_t i : options_.particles)
        values.insert(values.end(), {p.x[i - 1], p.y[i - 1], p.z[i - 1]});
    if (jsonl_) {
        JsonWriter j;
        j.begin();
        for (size_t c = 0; c < columns_.size(); ++c) j.key(columns_[c]).value(values[c]);
        out_ << j.end().str() << "\n";
    } else {
        for (size_t c = 0; c < columns_.size(); ++c) out_ << (c ? "," : "") << number(values[c]);
        out_ << "\n";
    }
    last_ = world.steps();
    ++rows_;
}

}  // namespace tether::cli
