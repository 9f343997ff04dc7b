/*
 * tether/plugin.h — the whole contract between Tether and a plugin.
 *
 * A plugin is a shared library that exports the two functions declared by
 * TETHER_PLUGIN() at the bottom of this file. When a scene first names one of
 * its kinds, the host opens the library, checks tether_plugin_abi_version()
 * against TETHER_ABI_VERSION and calls tether_plugin_register(), where the
 * plugin describes its kinds:
 *
 *   constraint  — moves particles toward satisfying a relation (a stick, a pin);
 *   collider    — keeps particles out of something (a box, a plane, a mesh);
 *   integrator  — advances time and decides when the host relaxes and collides.
 *
 * Every callback works on a whole batch: all items of its kind in one call,
 * over the host's structure-of-arrays particle storage. Items are fixed-size
 * records that the host owns and fills from the scene's parameters through the
 * kind's parameter schema, so a plugin never parses input and never allocates
 * per item. Callbacks run on the host's threads (see tether_step.independent),
 * must not keep pointers past the call, and must not call back into the host
 * except through tether_host.
 *
 * Versioning: TETHER_ABI_VERSION changes when a struct here changes in a way
 * an existing plugin would misread. Kind structs start with their own size, so
 * fields may be appended within one ABI version; the host reads only what the
 * plugin's size covers. See docs/plugin-abi.md for the full contract.
 */
#ifndef TETHER_PLUGIN_H
#define TETHER_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TETHER_ABI_VERSION 1u

/* Particle state, one array per field, owned by the host. Index i is particle i. */
typedef struct tether_particles {
    uint32_t count;
    float *x, *y, *z;          /* position */
    float *px, *py, *pz;       /* previous position (Verlet's x*) */
    float *ax, *ay, *az;       /* acceleration of this particle on top of gravity */
    const float *inv_mass;     /* 0 = immovable: no callback may move such a particle,
                                  nor store to it (items sharing it may run at once) */
} tether_particles;

/* What a callback knows about the step it runs in. */
typedef struct tether_step {
    float dt;                  /* the (sub)step's time step, seconds */
    float gravity[3];
    uint32_t pass;             /* relaxation pass, 0 .. passes-1; 0 marks a fresh (sub)step */
    uint32_t passes;
    uint64_t step;             /* steps completed before this one */
    uint32_t independent;      /* 1: the items of this call share no movable
                                  particle, so they may be projected in any order
                                  (SIMD lanes); the host may run several such calls
                                  of one kind at once, on different threads */
    float over_relaxation;     /* ω − 1 for successive over-relaxation: a kind that
                                  honours it moves each correction (1 + this) times
                                  as far (stick does). 0 = plain projection, which
                                  is what a zero-initialised step asks for; the
                                  host keeps ω in (0, 2) */
} tether_step;

/* ---- Parameters: how the host fills an item record from a scene ------- */

typedef enum tether_param_type {
    TETHER_NUMBER = 1,         /* float at offset */
    TETHER_BOOL = 2,           /* uint32_t 0 or 1 at offset */
    TETHER_PARTICLE = 3,       /* uint32_t particle index at offset; always required */
    TETHER_VEC3 = 4            /* float[3] at offset */
} tether_param_type;

/* A default of TETHER_DERIVED means "computed by init() when not given";
 * init() sees NaN in that field. */
#define TETHER_DERIVED (__builtin_nan(""))
#define TETHER_REQUIRED 1u     /* flag: the scene must give this parameter */

typedef struct tether_param {
    const char *name;
    tether_param_type type;
    uint32_t offset;           /* byte offset in the item record */
    uint32_t flags;            /* TETHER_REQUIRED or 0 */
    double default_value;      /* NUMBER, BOOL, every component of a VEC3; or TETHER_DERIVED */
    double min, max;           /* inclusive range for NUMBER and each VEC3 component */
    const char *doc;           /* one line, shown by `tether plugins` */
} tether_param;

/* Optional per-item check after the host filled the record: fill derived
 * fields, precompute, or refuse. Return 0, or write a message to err and
 * return non-zero. */
typedef int (*tether_init_fn)(const tether_particles *p, void *item, char *err, size_t err_size);

/* ---- Contacts: found by colliders, projected by the host --------------- */

/* C = n · Σ weight[i]·x[particle[i]] − target ≥ 0. The host moves each particle
 * by weight[i]·λ·n·inv_mass, λ chosen so that C = 0 after one correction (the
 * seed's p = Σ cᵢxᵢ, λ = 1/Σ cᵢ², mass-weighted). A body–world contact has
 * weights ≥ 0 summing to 1; a body–body contact negates one side's weights. */
#define TETHER_CONTACT_MAX 8
typedef struct tether_contact {
    uint32_t count;            /* particles used, 1 .. TETHER_CONTACT_MAX */
    uint32_t particle[TETHER_CONTACT_MAX];
    float weight[TETHER_CONTACT_MAX];
    float normal[3];           /* unit; the direction C grows */
    float target;
    float friction_static;     /* Coulomb coefficients for positional friction; */
    float friction_kinetic;    /* 0 and 0 = frictionless */
} tether_contact;

typedef struct tether_contacts {
    void *host;
    void (*emit)(void *host, const tether_contact *c);
} tether_contacts;

/* ---- Drawing: how a kind shows itself in pictures (optional) ------------- */

/* Points in world coordinates; colours from TETHER_RGBA. A line from a point
 * to itself is drawn as a dot a few pixels wide, whatever the picture's
 * scale: how a kind marks a point (a pin's anchor). Triangles are shaded by
 * their facing, so their winding does not matter. */
typedef struct tether_draw {
    void *host;
    void (*line)(void *host, const float a[3], const float b[3], uint32_t rgba);
    void (*triangle)(void *host, const float a[3], const float b[3], const float c[3], uint32_t rgba);
} tether_draw;

#define TETHER_RGBA(r, g, b, a) \
    ((uint32_t)(r) | ((uint32_t)(g) << 8) | ((uint32_t)(b) << 16) | ((uint32_t)(a) << 24))

/* ---- Kinds --------------------------------------------------------------- */

typedef struct tether_constraint_kind {
    uint32_t size;             /* sizeof(tether_constraint_kind) */
    const char *name;          /* what a scene writes: w:add("stick", {...}) */
    const char *doc;
    uint32_t item_size;        /* bytes per item record */
    const tether_param *params;
    uint32_t param_count;
    tether_init_fn init;       /* optional */
    /* Project items[0 .. count) once, in order. */
    void (*project)(tether_particles *p, void *items, uint32_t count, const tether_step *s);
    /* Optional: relative error of the items (|l − r| / r for a length),
     * accumulated: *sum_sq += Σ e², *max = max(*max, e). */
    void (*residual)(const tether_particles *p, const void *items, uint32_t count,
                     double *sum_sq, double *max);
    /* Optional: events a kind counts in its items (say, fallbacks taken),
     * reported by `tether run --json` as "kind.name". counter_names ends with
     * NULL; counters() adds the items' counts to totals[0 ..]. */
    const char *const *counter_names;
    void (*counters)(const void *items, uint32_t count, uint64_t *totals);
    /* Optional: draw the items (a stick coloured by its strain). Without it
     * the host draws lines between each item's particles. */
    void (*draw)(const tether_particles *p, const void *items, uint32_t count, const tether_draw *out);
} tether_constraint_kind;

typedef struct tether_collider_kind {
    uint32_t size;             /* sizeof(tether_collider_kind) */
    const char *name;
    const char *doc;
    uint32_t item_size;
    const tether_param *params;
    uint32_t param_count;
    tether_init_fn init;       /* optional */
    /* Optional: once per (sub)step, before relaxation; report contacts. */
    void (*detect)(const tether_particles *p, const void *items, uint32_t count, void *state,
                   const tether_step *s, const tether_contacts *out);
    /* Optional: in every relaxation pass, push particles out directly. */
    void (*project)(tether_particles *p, const void *items, uint32_t count, void *state,
                    const tether_step *s);
    /* Optional: derived data built from the items (a bounding-volume tree,
     * grouped bodies), rebuilt by the host whenever items are added; passed
     * to detect() and project() as state, freed by release(). It must be a
     * pure function of the items, so the host may rebuild it at any time. */
    void *(*prepare)(const tether_particles *p, const void *items, uint32_t count);
    void (*release)(void *state);
    /* Optional: draw the items (world pieces as triangles, a box as lines). */
    void (*draw)(const tether_particles *p, const void *items, uint32_t count, void *state,
                 const tether_draw *out);
} tether_collider_kind;

typedef struct tether_world tether_world;

/* What an integrator may ask of the host during its step. */
typedef struct tether_host {
    void (*detect)(tether_world *w, const tether_step *s); /* colliders' detect() */
    void (*relax)(tether_world *w, const tether_step *s);  /* all relaxation passes */
} tether_host;

typedef struct tether_integrator_kind {
    uint32_t size;             /* sizeof(tether_integrator_kind) */
    const char *name;          /* tether.world{integrator = name} */
    const char *doc;
    uint32_t settings_size;    /* bytes of the settings record (e.g. damping) */
    const tether_param *params;/* read from the tether.world{...} table */
    uint32_t param_count;
    tether_init_fn init;       /* optional; item = the settings record */
    /* Advance the world by s->dt: move particles, then call host->detect and
     * host->relax as the scheme needs. */
    void (*step)(const tether_host *host, tether_world *w, tether_particles *p,
                 const void *settings, const tether_step *s);
} tether_integrator_kind;

/* ---- Registration -------------------------------------------------------- */

typedef struct tether_registry {
    uint32_t abi_version;      /* the host's TETHER_ABI_VERSION */
    void *host;
    /* Each returns 0, or non-zero when the host refuses the kind (the host
     * reports why); kinds and their strings and schemas must outlive the plugin. */
    int (*constraint)(void *host, const tether_constraint_kind *k);
    int (*collider)(void *host, const tether_collider_kind *k);
    int (*integrator)(void *host, const tether_integrator_kind *k);
} tether_registry;

#if defined(_WIN32)
#define TETHER_EXPORT __declspec(dllexport)
#else
#define TETHER_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
#define TETHER_EXTERN_C extern "C"
#else
#define TETHER_EXTERN_C
#endif

/* Defines the plugin's two entry points; register_fn(const tether_registry *)
 * returns 0 on success. */
#define TETHER_PLUGIN(register_fn)                                                          \
    TETHER_EXTERN_C TETHER_EXPORT uint32_t tether_plugin_abi_version(void) {              \
        return TETHER_ABI_VERSION;                                                          \
    }                                                                                       \
    TETHER_EXTERN_C TETHER_EXPORT int tether_plugin_register(const tether_registry *r) {  \
        return register_fn(r);                                                              \
    }

#ifdef __cplusplus
}
#endif

#endif /* TETHER_PLUGIN_H */
