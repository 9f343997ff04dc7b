#include "core/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tether {

bool parse_solver(const std::string &name, Solver *out) {
    if (name == "gauss_seidel") return *out = Solver::gauss_seidel, true;
    if (name == "coloured") return *out = Solver::coloured, true;
    if (name == "coloured_scalar") return *out = Solver::coloured_scalar, true;
    return false;
}

const char *solver_name(Solver s) {
    return s == Solver::coloured ? "coloured" : s == Solver::coloured_scalar ? "coloured_scalar" : "gauss_seidel";
}

World::World(const tether_integrator_kind *integrator, std::vector<std::byte> integrator_settings,
             const WorldSettings &settings)
    : settings_(settings), integrator_(integrator), integrator_settings_(std::move(integrator_settings)) {
    group_passes_.push_back(settings.iterations);
}

World::~World() {
    for (ColliderBatch &c : colliders_)
        if (c.state && c.kind->release) c.kind->release(c.state);
}

uint32_t World::add_particle(const float pos[3], float inverse_mass) {
    islands_dirty_ = true;
    state_edited();
    return particles_.add(pos[0], pos[1], pos[2], inverse_mass);
}

void World::refresh_inert() {
    for (ConstraintBatch &b : constraints_) b.refresh_inert(particles_.inv_mass);
}

void World::wake(uint32_t particle) {
    if (islands_.wake(particles_, particle)) refresh_inert();
}

void World::wake_all() {
    if (islands_.wake_all(particles_)) refresh_inert();
}

// A moving particle in a contact with a sleeping island's wakes it. One at
// rest does not: a body woken at the edge of a sleeping pile, leaning on its
// neighbours, would otherwise wake them, and they theirs, and the whole pile.
void World::wake_touched() {
    for (const tether_contact &c : contacts_.list()) {
        bool moving = false, sleeping = false;
        for (uint32_t k = 0; k < c.count; ++k) {
            moving |= islands_.moving(particles_, c.particle[k], settings_.sleep, settings_.dt);
            sleeping |= islands_.asleep(c.particle[k]);
        }
        if (moving && sleeping)
            for (uint32_t k = 0; k < c.count; ++k) wake(c.particle[k]);
    }
}

uint32_t World::add_group(uint32_t iterations) {
    group_passes_.push_back(iterations);
    groups_changed_ = true;
    return group_count() - 1;
}

void World::set_solver(Solver solver, uint32_t threads) {
    settings_.solver = solver;
    settings_.threads = std::max(1u, threads);
    pool_.reset();
}

void World::set_iterations(uint32_t iterations) {
    settings_.iterations = iterations;
    group_passes_[0] = iterations;
    groups_changed_ = true;
}

ConstraintBatch &World::batch_for(const tether_constraint_kind *kind) {
    for (ConstraintBatch &b : constraints_)
        if (b.kind() == kind) return b;
    return constraints_.emplace_back(kind);
}

uint32_t World::add_constraint(const tether_constraint_kind *kind, const void *record,
                               const std::vector<uint32_t> &particles, uint32_t group) {
    // The islands it joins wake; all are regrouped at the next step.
    for (const uint32_t i : particles) wake(i);
    islands_dirty_ = true;
    state_edited();
    const bool inert = std::all_of(particles.begin(), particles.end(),
                                   [&](uint32_t i) { return particles_.inv_mass[i] == 0; });
    return batch_for(kind).add(record, particles, group, inert);
}

static ColliderBatch *find_batch(std::vector<ColliderBatch> &batches, const tether_collider_kind *kind) {
    auto it = std::find_if(batches.begin(), batches.end(), [&](const ColliderBatch &b) { return b.kind == kind; });
    return it == batches.end() ? nullptr : &*it;
}

void *World::constraint_record(const tether_constraint_kind *kind, uint32_t id) {
    return batch_for(kind).item(id);
}

void *World::collider_record(const tether_collider_kind *kind, uint32_t id) {
    return find_batch(colliders_, kind)->items.data() + size_t(id) * kind->item_size;
}

void World::collider_changed(const tether_collider_kind *kind) {
    state_edited();
    find_batch(colliders_, kind)->dirty = true;
}

uint32_t World::add_collider(const tether_collider_kind *kind, const void *record) {
    state_edited();
    ColliderBatch *it = find_batch(colliders_, kind);
    if (!it) it = &colliders_.emplace_back(ColliderBatch{kind, {}, 0});
    const auto *bytes = static_cast<const std::byte *>(record);
    it->items.insert(it->items.end(), bytes, bytes + kind->item_size);
    ++it->count;
    it->dirty = true;
    any_detect_ |= kind->detect != nullptr;
    any_collider_project_ |= kind->project != nullptr;
    return it->count - 1;
}

void World::prepare() {
    if (islands_dirty_ && settings_.sleep.enabled) {
        std::vector<std::pair<const uint32_t *, size_t>> lists;
        std::vector<uint32_t> per_item;
        for (const ConstraintBatch &b : constraints_)
            lists.push_back({b.particles().data(), b.size()}), per_item.push_back(b.per_item());
        if (islands_.rebuild(particles_, lists, per_item)) refresh_inert();
    }
    islands_dirty_ = false;
    for (ConstraintBatch &b : constraints_)
        b.prepare(group_passes_, groups_changed_, settings_.solver, particles_.inv_mass);
    if (settings_.threads > 1 && !pool_) pool_ = std::make_unique<ThreadPool>(settings_.threads);
    groups_changed_ = false;
    // A collider's prepare() sees the masses as the scene gave them, asleep
    // or not: it may tell the static world (immovable for good) from bodies
    // by them, and a body that sleeps now is not part of the world.
    std::vector<float> given;
    for (ColliderBatch &c : colliders_) {
        if (!c.dirty || !c.kind->prepare) continue;
        if (c.state && c.kind->release) c.kind->release(c.state);
        tether_particles view = particles_.view();
        if (islands_.sleeping() > 0) {
            if (given.empty()) islands_.awake_inv_masses(particles_, given);
            view.inv_mass = given.data();
        }
        c.state = c.kind->prepare(&view, c.items.data(), c.count);
        c.dirty = false;
    }
    passes_ = 0;
    for (const ConstraintBatch &b : constraints_)
        for (uint32_t pass = passes_; b.active_in_pass(pass) > 0; ++pass) passes_ = pass + 1;
    // Contacts and colliders are relaxed with the world's own pass count even
    // when no constraint needs that many.
    if (any_detect_ || any_collider_project_) passes_ = std::max(passes_, settings_.iterations);
}

const tether_host World::host_calls_ = {&World::host_detect, &World::host_relax};

bool World::step() {
    if (divergence_) return false;
    prepare();
    view_ = particles_.view();
    if (settings_.watchdog && !watchdog_.armed()) {
        Divergence d;
        if (!watchdog_.arm(particles_, settings_.gravity, settings_.dt, steps_, &d)) return stop(d);
    }
    tether_step s{};
    s.dt = settings_.dt;
    std::copy(std::begin(settings_.gravity), std::end(settings_.gravity), s.gravity);
    s.passes = passes_;
    s.step = steps_;
    {
        // The whole step; integration is what its other stages leave.
        StageTimer timer(profile_.get(), nullptr, "step", "");
        integrator_->step(&host_calls_, this, &view_, integrator_settings_.data(), &s);
    }
    ++steps_;
    if (settings_.sleep.enabled) {
        wake_touched();
        if (islands_.settle(particles_, settings_.sleep, settings_.dt, contacts_.list())) refresh_inert();
    }
    if (settings_.watchdog) {
        StageTimer timer(profile_.get(), &watchdog_, "watchdog", "");
        Divergence d;
        if (!watchdog_.check(particles_, settings_.dt, steps_, &d)) return stop(d);
    }
    return true;
}

bool World::stop(const Divergence &d) {
    divergence_ = d;
    double worst = -1;
    for (ConstraintBatch &b : constraints_) {
        if (!b.kind()->residual || b.active() == 0) continue;
        double sum = 0, max = 0;
        b.kind()->residual(&view_, b.items(), b.active(), &sum, &max);
        if (!(max <= worst)) worst = max, divergence_kind_ = b.kind()->name;  // NaN counts as worst
    }
    return false;
}

std::string World::divergence_message() const {
    if (!divergence_) return "";
    const Divergence &d = *divergence_;
    const Particles &p = particles_;
    char text[512];
    std::snprintf(text, sizeof text,
                  "diverged at step %llu: %s (kinetic energy %.3g J against the scene's scale %.3g J); "
                  "worst particle #%u at (%g, %g, %g)%s%s",
                  (unsigned long long)d.step, d.reason.c_str(), d.kinetic_energy, d.energy_scale, d.particle + 1,
                  double(p.x[d.particle]), double(p.y[d.particle]), double(p.z[d.particle]),
                  divergence_kind_.empty() ? "" : "; largest constraint error in kind ", divergence_kind_.c_str());
    return text;
}

void World::enable_profile() {
    if (!profile_) profile_ = std::make_unique<Profile>();
}

void World::host_detect(tether_world *w, const tether_step *s) { static_cast<World *>(w)->detect(*s); }
void World::host_relax(tether_world *w, const tether_step *s) { static_cast<World *>(w)->relax(*s); }

void World::detect(const tether_step &s) {
    if (!any_detect_) return;
    contacts_.clear();
    const tether_contacts sink = contacts_.sink();
    for (const ColliderBatch &c : colliders_)
        if (c.kind->detect) {
            StageTimer timer(profile_.get(), c.kind, "detect ", c.kind->name);
            c.kind->detect(&view_, c.items.data(), c.count, c.state, &s, &sink);
        }
}

void World::relax(const tether_step &step) {
    tether_step s = step;
    s.over_relaxation = 0;
    const bool accelerate = Acceleration::enabled(settings_.acceleration);
    if (accelerate) acceleration_.begin(settings_.acceleration, particles_.size());
    for (uint32_t pass = 0; pass < s.passes; ++pass) {
        s.pass = pass;
        if (accelerate) {
            StageTimer timer(profile_.get(), &acceleration_, "acceleration", "");
            acceleration_.before_pass(particles_, pass + 1 == s.passes);
            s.over_relaxation = acceleration_.over_relaxation();
        }
        for (ConstraintBatch &b : constraints_) {
            // Gauss–Seidel ranges of every group still relaxing are adjacent
            // slots: one call takes them all.
            const std::vector<ConstraintBatch::Range> &ranges = b.ranges();
            const ConstraintBatch::Range none{0, 0, 0, false, ConstraintBatch::kNoDomain, ConstraintBatch::kNoDomain};
            ConstraintBatch::Range merged = none;
            for (size_t i = 0; i < ranges.size(); ++i) {
                const ConstraintBatch::Range &r = ranges[i];
                if (r.passes <= pass) break;
                if (!r.independent && !merged.independent && merged.end == r.begin && merged.end > merged.begin) {
                    merged.end = r.end;
                    continue;
                }
                if (merged.end > merged.begin) project(b, merged, s);
                merged = none;
                if (r.independent && r.in_cell()) {
                    // A pass count's cells are adjacent ranges: one parallel call takes them all.
                    size_t last = i + 1;
                    while (last < ranges.size() && ranges[last].in_cell() && ranges[last].passes == r.passes) ++last;
                    project_cells(b, &ranges[i], uint32_t(last - i), s);
                    i = last - 1;
                    continue;
                }
                merged = r;
            }
            if (merged.end > merged.begin) project(b, merged, s);
        }
        // Before contacts and colliders, so an extrapolation never has the last word against a wall.
        if (accelerate) {
            StageTimer timer(profile_.get(), &acceleration_, "acceleration", "");
            acceleration_.after_constraints(particles_);
        }
        if (!contacts_.empty()) {
            StageTimer timer(profile_.get(), &contacts_, "contacts", "");
            contacts_.project(view_, s.dt);
        }
        if (any_collider_project_)
            for (const ColliderBatch &c : colliders_)
                if (c.kind->project) {
                    StageTimer timer(profile_.get(), c.kind, "collider ", c.kind->name);
                    c.kind->project(&view_, c.items.data(), c.count, c.state, &s);
                }
    }
}

namespace {

// Below this many items a range is not worth waking other threads for.
constexpr uint32_t kItemsPerThread = 2048;

struct SplitRange {
    const tether_constraint_kind *kind;
    tether_particles *view;
    std::byte *items;
    uint32_t count;
    const tether_step *step;
};

void project_share(void *context, uint32_t worker, uint32_t workers) {
    const SplitRange &r = *static_cast<SplitRange *>(context);
    const uint32_t begin = uint32_t(uint64_t(r.count) * worker / workers);
    const uint32_t end = uint32_t(uint64_t(r.count) * (worker + 1) / workers);
    if (end > begin) r.kind->project(r.view, r.items + size_t(begin) * r.kind->item_size, end - begin, r.step);
}

// A pass count's cells: worker w owns the domains d with d·workers/kDomains
// = w, a stretch of particles, and projects, in order, every cell whose
// domains it all owns; the cells that span two workers' domains wait.
uint32_t owner(uint32_t domain, uint32_t workers) {
    return uint32_t(uint64_t(domain) * workers / ConstraintBatch::kDomains);
}

bool one_owner(const ConstraintBatch::Range &r, uint32_t workers) {
    return owner(r.first_domain, workers) == owner(r.last_domain, workers);
}

struct SplitCells {
    ConstraintBatch *batch;
    tether_particles *view;
    const ConstraintBatch::Range *ranges;
    uint32_t count;
    const tether_step *step;
};

void project_cells_share(void *context, uint32_t worker, uint32_t workers) {
    const SplitCells &j = *static_cast<SplitCells *>(context);
    const tether_constraint_kind *kind = j.batch->kind();
    for (uint32_t i = 0; i < j.count; ++i) {
        const ConstraintBatch::Range &r = j.ranges[i];
        if (one_owner(r, workers) && owner(r.first_domain, workers) == worker)
            kind->project(j.view, j.batch->slot(r.begin), r.end - r.begin, j.step);
    }
}

}  // namespace

void World::project_cells(ConstraintBatch &b, const ConstraintBatch::Range *ranges, uint32_t count,
                          const tether_step &step) {
    {
        StageTimer timer(profile_.get(), b.kind(), "constraint ", b.kind()->name);
        tether_step s = step;
        s.independent = 1;
        SplitCells split{&b, &view_, ranges, count, &s};
        if (pool_) pool_->run(project_cells_share, &split);
        else project_cells_share(&split, 0, 1);
    }
    // Cells of one worker's domains sit inside those spanning several, and
    // come before them: the spanning ones follow, in order.
    const uint32_t workers = pool_ ? pool_->size() : 1;
    for (uint32_t i = 0; i < count; ++i)
        if (!one_owner(ranges[i], workers)) project(b, ranges[i], step);
}

void World::project(ConstraintBatch &b, const ConstraintBatch::Range &r, const tether_step &step) {
    StageTimer timer(profile_.get(), b.kind(), "constraint ", b.kind()->name);
    tether_step s = step;
    s.independent = r.independent;
    const uint32_t n = r.end - r.begin;
    if (pool_ && r.independent && n >= kItemsPerThread * pool_->size()) {
        SplitRange split{b.kind(), &view_, b.slot(r.begin), n, &s};
        pool_->run(project_share, &split);
    } else {
        b.kind()->project(&view_, b.slot(r.begin), n, &s);
    }
}

uint64_t World::state_hash() const {
    uint64_t h = 14695981039346656037ull;
    for (const std::vector<float> *field : {&particles_.x, &particles_.y, &particles_.z, &particles_.px,
                                            &particles_.py, &particles_.pz})
        for (const float f : *field) {
            uint32_t bits;
            std::memcpy(&bits, &f, 4);
            for (int k = 0; k < 4; ++k) h = (h ^ ((bits >> (8 * k)) & 0xFF)) * 1099511628211ull;
        }
    return h;
}

Stats World::stats() {
    prepare();
    view_ = particles_.view();
    Stats st;
    st.steps = steps_;
    st.particles = particles_.size();
    double sum_sq = 0, max = 0;
    uint64_t measured = 0;
    // A sleeping island's constraints are inert but still stretched as they
    // were when it fell asleep: measured, or a sleeping cloth would report 0.
    const bool sleeping = islands_.sleeping() > 0;
    for (ConstraintBatch &b : constraints_) {
        st.constraints[b.kind()->name] += b.size();
        st.colours = std::max(st.colours, b.colours());
        st.inert_constraints += b.inert();
        const tether_constraint_kind *k = b.kind();
        if (k->counters && b.size() > 0) {
            std::vector<uint64_t> totals;
            for (const char *const *name = k->counter_names; *name; ++name) totals.push_back(0);
            k->counters(b.items(), b.size(), totals.data());
            for (size_t c = 0; c < totals.size(); ++c)
                st.counters[std::string(k->name) + "." + k->counter_names[c]] += totals[c];
        }
        const uint32_t items = sleeping ? b.size() : b.active();
        if (b.kind()->residual && items > 0) {
            b.kind()->residual(&view_, b.items(), items, &sum_sq, &max);
            measured += items;
        }
    }
    for (const ColliderBatch &c : colliders_) st.colliders[c.kind->name] += c.count;
    st.max_stretch = max;
    st.rms_stretch = measured ? std::sqrt(sum_sq / double(measured)) : 0;

    const Particles &p = particles_;
    const double dt = settings_.dt;
    const float *g = settings_.gravity;
    for (uint32_t i = 0; i < p.size(); ++i) {
        const float w = p.inv_mass[i];
        const bool finite = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]);
        st.has_nan |= !finite;
        if (w == 0 || !finite) continue;
        const double m = 1.0 / w;
        const double vx = (p.x[i] - p.px[i]) / dt, vy = (p.y[i] - p.py[i]) / dt, vz = (p.z[i] - p.pz[i]) / dt;
        st.kinetic_energy += 0.5 * m * (vx * vx + vy * vy + vz * vz);
        st.potential_energy -= m * (g[0] * p.x[i] + g[1] * p.y[i] + g[2] * p.z[i]);
    }
    st.islands = islands_.count();
    st.sleeping_islands = islands_.sleeping();
    st.island_steps_skipped = islands_.steps_skipped();
    if (Acceleration::enabled(settings_.acceleration)) {
        st.counters["acceleration.restarts"] = acceleration_.restarts();
        st.counters["acceleration.weakened"] = acceleration_.weakened();
    }
    st.contacts = contacts_.size();
    st.max_penetration = contacts_.max_penetration(view_);
    return st;
}

}  // namespace tether
