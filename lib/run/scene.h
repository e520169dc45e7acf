/* scene.h: scene files, everything about a fluid run that is not the
 * structure (mv-scene(5)): plain "key value ..." lines in data/scenes/,
 * selected by name or path, with key=value overrides. */
#ifndef MV_SCENE_H
#define MV_SCENE_H

#include <stdio.h>

#include "base/err.h"
#include "fluid/fluid.h"

/* The initial field. */
enum { MV_INIT_REST, MV_INIT_TAYLOR_GREEN, MV_INIT_SHEAR_LAYER };
/* Spreading and interpolation: the paper's (interact.h) or the
 * divergence-free pair (dfib.h). */
enum { MV_INTERP_STANDARD, MV_INTERP_DIVFREE };
/* Where the immersed structure comes from: none, the input stream, or
 * generated (ib.h; membrane.h). */
enum { MV_STRUCT_NONE, MV_STRUCT_STREAM, MV_STRUCT_MEMBRANE, MV_STRUCT_ELLIPSE, MV_STRUCT_CYLINDER };

#define MV_SCENE_MAXKEYS 96

typedef struct {
	char source[512];        /* the file read */
	int dim, n[3], bc[3];
	double lo[3], size[3];   /* cm */
	double rho, mu, dt, t_end;
	double t_start;          /* the run's time at step 0 (s): a window of a beat */
	int convection, viscosity;   /* on/off; MV_VISC_* */
	int pressure;            /* 0 projection, 1 exact (coupled solve at walls) */
	double explicit_limit, cfl_max;
	int init, plane[2];      /* initial field and its plane (axes) */
	double init_u, init_waves, init_delta, init_eps;
	double force[3];         /* uniform body force density, dyn/cm^3 */
	char drive[512];         /* time series file "t dp_mmHg" ("" none) */
	int drive_axis;          /* force along it is -dp / box length */
	int straightener;        /* on/off: the paper's flow straightener */
	double straightener_at;  /* its slab centre along drive_axis, cm */
	double straightener_eta; /* g/(cm^3 s); 0: rho / (4 dt) as in the paper */
	int meter_axis;          /* flux meter: plane normal to this axis */
	double meter_at;         /* at this coordinate (nearest face plane) */
	long diag_every, output_every, checkpoint_every;
	char output[512], checkpoint[512];
	int output_axis;         /* -1: full field; else a plane normal to it */
	double output_at;
	/* the immersed structure */
	int structure;           /* MV_STRUCT_* */
	int kernel;              /* MV_KERNEL_* */
	int interpolation;       /* MV_INTERP_*: the paper's S, J or dfib.h's */
	long layers;             /* concentric copies of a generated curve */
	double spacing;          /* between layers, in grid cells */
	double ds;               /* point spacing of a generated structure, grid cells */
	double radius[2];        /* circle radius / ellipse semi-axes (x, y), cm */
	double centre[3];        /* cm */
	double stiffness;        /* total link kappa over the layers, dyn/cm */
	double wall_margin;      /* cm a point must keep from walls */
	int dt_auto;             /* on: dt = dt_factor x the IB stability estimate */
	double dt_factor;        /* (the old name dt_safety is read as it) */
	long structure_every;    /* Lagrangian snapshot (mv stream + VTK) every N steps */
	/* the valve in its chamber (data/scenes/chamber.scene) */
	int meter_ring;          /* on: Q, the flux through the valve ring (meter.h) */
	int straightener_flux;   /* MV_STRAIGHT_*: the mean velocity the straightener keeps */
	int start;               /* MV_START_*: released, balanced or relaxed */
	double papillary_shift[3];  /* cm; NAN: the stream's motion */
	double papillary_times[5];  /* s; NAN: the stream's motion */
	double link_max;         /* refuse links longer than this many cells (0: any) */
	int need_partition;      /* on: refuse a structure without its partition */
	int partition;           /* MV_PARTITION_*: the net's points as points, or as a wall */
	int need_drive;          /* on: refuse a run without a drive */
	unsigned char given[MV_SCENE_MAXKEYS];   /* values of each key's last setting */
	int line[MV_SCENE_MAXKEYS];   /* where it was set: the file's line, -1 --set, 0 default */
} mv_scene;

/* The straightener's mean axial velocity: the box mean of u_axis, or the
 * ring's flux of the last step over the box's cross-section (the paper). */
enum { MV_STRAIGHT_MEAN, MV_STRAIGHT_RING };
/* Targets at t = 0: anchored where the stream puts them (default: on
 * their vertices, released), or where each spring balances its vertex's
 * link force, X_t = X - F/k (balanced), or at the stream's anchors with
 * the structure moved to its static equilibrium under its links and
 * springs (relaxed, relax.h): in the last two nothing moves until the
 * drive does. */
enum { MV_START_RELEASED, MV_START_BALANCED, MV_START_RELAXED };
/* partition points: the net's target points step as any; wall: all but
 * ring 1 of each layer become a wall on the grid (ib/wall.h). */
enum { MV_PARTITION_POINTS, MV_PARTITION_WALL };
/* The word of a MV_START_* code ("released", ...). */
const char *mv_scene_start_name(int start);

/* Defaults, then the scene name (data/scenes/NAME.scene) or path. */
int mv_scene_load(mv_scene *sc, const char *name, mv_err *e);
/* mv_scene_load, then the nsets "key=value" overrides sets[] in order. */
int mv_scene_load_set(mv_scene *sc, const char *name, const char *const *sets, int nsets,
                      mv_err *e);
/* One "key=value" override (values separated by commas or blanks). */
int mv_scene_set(mv_scene *sc, const char *keyval, mv_err *e);
/* Cross-key checks (counts against dim, positive sizes, ...). */
int mv_scene_check(const mv_scene *sc, mv_err *e);
/* The finest grid spacing (cm): what a structure's spacing is held to. */
double mv_scene_grid_h(const mv_scene *sc);
/* The fluid options the scene implies. */
void mv_scene_fluid_opts(const mv_scene *sc, mv_fluid_opts *o);
/* Writes every key and its value, one per line, prefixed by lead. */
void mv_scene_print(const mv_scene *sc, FILE *f, const char *lead);

#endif
