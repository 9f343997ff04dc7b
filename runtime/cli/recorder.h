#pragma once
// tether run --record FILE.csv|FILE.jsonl: chosen quantities per step, one
// row each, with the same column names in both formats, so pandas
// (read_csv, read_json(lines=True)) and gnuplot read them directly. Rows are
// the state before the run's first step, then after every N-th step, and
// after the last.
#include "cli/options.h"
#include "core/world.h"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace tether::cli {

struct RecordOptions {
    std::string file;
    std::vector<uint32_t> particles;  // 1-based, as p.index in Lua
    long long every = 1;
};

// The --record, --record-particles and --record-every rows of a command's options.
std::vector<Option> record_options(RecordOptions *o);

// "1,5,9" or ranges "1-4,9": 1-based particle indices, in the order given.
bool parse_particle_list(const std::string &text, std::vector<uint32_t> *out, std::string *error);

class Recorder {
public:
    // Checks the particles against the world, opens the file, writes the
    // header and the first row; false with *error set otherwise.
    bool open(const RecordOptions &options, World &world, std::string *error);
    bool active() const { return out_.is_open(); }
    // After each step: writes a row when one is due.
    void stepped(World &world);
    // After the last step: writes it if not yet written; false when writing failed.
    bool close(World &world, std::string *error);
    uint64_t rows() const { return rows_; }

private:
    void row(World &world);
    RecordOptions options_;
    bool jsonl_ = false;
    std::vector<std::string> columns_;
    std::ofstream out_;
    uint64_t start_ = 0, last_ = 0, rows_ = 0;
};

}  // namespace tether::cli
