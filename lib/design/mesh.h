/* mesh.h: the leaflet fiber mesh, chordae trees and coefficients of the
 * design problem (paper: "Construction of the model mitral valve",
 * appendix "Further details of discretization", "Scaling of coefficients
 * in the trees"; mv-model(7) sections 2-4).  Indices j (column, 1..N) and
 * k (row) are 1-based as in the paper. */
#ifndef MV_MESH_H
#define MV_MESH_H

#include "base/err.h"
#include "design/params.h"
#include "stream/stream.h"

typedef struct {
	long N;
	long mr;      /* hoop rows: max(1, N/64) */
	long me;      /* edge-connector rows: max(1, N/64) unless chosen */
	long kR;      /* ring row, N/2 + 1 + mr */
	long kedge;   /* first periodic row, N/2 + 1 - me */
} mv_layout;

/* The layout of N columns with edge_rows edge-connector rows (0: the
 * paper's max(1, N/64)); edge_rows must lie in 0 ... N/4. */
void mv_layout_init(mv_layout *L, long N, long edge_rows);
/* The layout of a mesh stream of N columns: its metadata edge_rows when
 * there (mv-mesh writes it when not the rule), else the rule.  0 or 1. */
int mv_layout_of(mv_layout *L, const mv_stream *s, long N, mv_err *e);
long mv_layout_katt(const mv_layout *L, long j);   /* chordae attachment row */
long mv_layout_kmin(const mv_layout *L, long j);   /* lowest row of column j */
int mv_layout_exists(const mv_layout *L, long j, long k);
int mv_layout_periodic(const mv_layout *L, long k);
/* Column next to j in direction dj = +-1 in row k (wrapping in periodic
 * rows), or 0 when (j+dj, k) does not exist. */
long mv_layout_neighbour(const mv_layout *L, long j, long k, int dj);

enum { MV_TREE_ANT, MV_TREE_COMM, MV_TREE_POST };
typedef struct {
	long leaves;   /* n */
	int kind;      /* MV_TREE_* */
	long first;    /* first column j of its leaves */
} mv_tree_info;

#define MV_NTREES 8
/* The eight trees of mv-model(7) section 4 at this N. */
void mv_mesh_trees(long N, mv_tree_info tr[MV_NTREES]);

/* Link coefficients of tree links: gamma (dyn) and c (cm) of the link
 * from heap node `node` (1..n-1; leaf slots n..2n-1) to its parent. */
void mv_mesh_tree_coeff(const mv_params *p, long N, const mv_tree_info *t, long node,
                        double *gamma, double *c);

/* Unit tension tau (dyn) of a parameter set. */
double mv_mesh_tau(const mv_params *p);

/* Reads the ring stream and builds the complete design problem: vertices
 * (regions ring, anterior, posterior, chordae, papillary; columns j k
 * tree node) and links (law decreasing, columns tmax lscale kind tree
 * gen), with the initial guess of mv-model(7) sections 2 and 4. */
int mv_mesh_build(const mv_stream *ring, const mv_params *p, mv_stream **out, mv_err *e);

/* The design mesh at N with coefficients p from the ring metadata of s
 * (radius, dip, anterior_angle): the mesh s would be if p made it. */
int mv_mesh_rebuild(const mv_stream *s, long N, const mv_params *p, mv_stream **out, mv_err *e);
/* 1 when the links of a and b carry the same coefficients (tmax,
 * lscale), exactly. */
int mv_mesh_same_coeffs(const mv_stream *a, const mv_stream *b);
/* 1 when a and b have the same vertex count and the same links (a, b). */
int mv_mesh_same_links(const mv_stream *a, const mv_stream *b);

#endif
