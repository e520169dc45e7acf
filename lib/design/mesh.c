/* mesh.c: the design problem of mv-model(7) sections 2-4.
 *
 * Leaflets: a quadrilateral fiber mesh of columns j = 1..N (anterior
 * j <= N/2) and rows k up to the ring row kR.  Circumferential fibers run
 * along rows, radial fibers along columns; each link carries the
 * decreasing-tension law T = alpha du (1 - 1/(1 + L^2/(a du)^2)) (the
 * paper's discrete equation times du dv).  The free edge (row katt(j))
 * attaches to eight binary chordae trees, whose link coefficients scale by
 * generation (appendix "Scaling of coefficients in the trees").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "design/mesh.h"
#include "base/opt.h"
#include "design/params.h"
#include "design/ring.h"
#include "stream/stream.h"

static long
lmax(long a, long b)
{
	return a > b ? a : b;
}

/* The paper's count of hoop rows, and of edge-connector rows by default. */
static long
rule_rows(long N)
{
	return lmax(1, N / 64);
}

void
mv_layout_init(mv_layout *L, long N, long edge_rows)
{
	L->N = N;
	L->mr = rule_rows(N);
	L->me = edge_rows > 0 ? edge_rows : rule_rows(N);
	L->kR = N / 2 + 1 + L->mr;
	L->kedge = N / 2 + 1 - L->me;
}

/* The free edge's lowest row is N/4 + 1 (mv_layout_katt): more edge rows
 * than N/4 would reach below it. */
static int
check_edge_rows(double rows, long N, const char *what, mv_err *e)
{
	if (!(rows >= 0 && rows <= (double)(N / 4) && rows == floor(rows)))
		return mv_err_set(e, "%s %g: expected a whole number of edge-connector rows from 1 "
		                  "to N/4 = %ld (0: the rule max(1, N/64))", what, rows, N / 4);
	return 0;
}

int
mv_layout_of(mv_layout *L, const mv_stream *s, long N, mv_err *e)
{
	double rows = 0;

	if (mv_meta_get(s, "edge_rows") &&
	    (mv_meta_double(s, "edge_rows", &rows, e) ||
	     check_edge_rows(rows, N, "metadata edge_rows", e)))
		return 1;
	mv_layout_init(L, N, (long)rows);
	return 0;
}

long
mv_layout_katt(const mv_layout *L, long j)
{
	long h = L->N / 2, jp = j <= h ? j : j - h;

	return jp <= L->N / 4 ? h - (jp - 1) : jp;
}

long
mv_layout_kmin(const mv_layout *L, long j)
{
	long ka = mv_layout_katt(L, j);

	return ka < L->kedge ? ka : L->kedge;
}

int
mv_layout_exists(const mv_layout *L, long j, long k)
{
	return j >= 1 && j <= L->N && k <= L->kR && k >= mv_layout_kmin(L, j);
}

int
mv_layout_periodic(const mv_layout *L, long k)
{
	return k >= L->kedge;
}

long
mv_layout_neighbour(const mv_layout *L, long j, long k, int dj)
{
	long jn = j + dj;

	if (mv_layout_periodic(L, k))
		jn = (jn + L->N - 1) % L->N + 1;
	return mv_layout_exists(L, jn, k) ? jn : 0;
}

void
mv_mesh_trees(long N, mv_tree_info tr[MV_NTREES])
{
	static const long div[MV_NTREES] = {4, 4, 16, 16, 8, 8, 16, 16};
	static const int kind[MV_NTREES] = {MV_TREE_ANT,  MV_TREE_ANT,  MV_TREE_COMM, MV_TREE_COMM,
	                                    MV_TREE_POST, MV_TREE_POST, MV_TREE_COMM, MV_TREE_COMM};
	long first = 1;
	int t;

	for (t = 0; t < MV_NTREES; t++) {
		tr[t].leaves = N / div[t];
		tr[t].kind = kind[t];
		tr[t].first = first;
		first += tr[t].leaves;
	}
}

double
mv_mesh_tau(const mv_params *p)
{
	return mv_params_get(p, "tau_pressure") * MV_MMHG / mv_params_get(p, "tau_length");
}

static long
ilog2(long n)
{
	long l = 0;

	while ((1L << (l + 1)) <= n)
		l++;
	return l;
}

void
mv_mesh_tree_coeff(const mv_params *p, long N, const mv_tree_info *t, long node, double *gamma,
                   double *c)
{
	static const char *mult[] = {"mult_ant", "mult_comm", "mult_post"};
	double tau = mv_mesh_tau(p), ell = mv_params_get(p, "ell");
	double f = (double)t->leaves / (double)N;
	double g_leaves = f * mv_params_get(p, mult[t->kind]) * mv_params_get(p, "tree_scale") * tau;
	double g_root = g_leaves * mv_params_get(p, "root_ratio");
	long n = t->leaves, l = ilog2(n), d = node >= n ? l : ilog2(node);
	double g0 = g_leaves / (double)n, m = 2 * pow(g_root / g_leaves, 1.0 / (double)l);
	double c0 = ell / (double)N * mv_params_get(p, "leaf_length");
	double q = pow(ell / mv_params_get(p, "root_div") / c0, 1.0 / (double)l);

	if (node >= n) {   /* leaf link */
		*gamma = g0;
		*c = c0;
		return;
	}
	*gamma = node == 1 ? g_root : g0 * pow(m, (double)(l - d));
	*c = c0 * pow(q, (double)(l - d));
}

/* ---- building the stream ----------------------------------------------- */

typedef struct {
	const mv_params *p;
	mv_layout L;
	mv_tree_info tr[MV_NTREES];
	long *idx;          /* vertex of (j, k): idx[j * (kR + 1) + k], -1 none */
	long *tree_base;    /* vertex of tree t's root; nodes follow */
	long nv, nl;
	double tau, ell, du;
	/* columns */
	double *x, *y, *z, *vj, *vk, *vtree, *vnode;
	mv_col *vregion;
	double *la, *lb, *tmax, *lscale, *ltree, *lgen;
	mv_col *lregion, *llaw, *lkind;
} builder;

static long *
at(builder *b, long j, long k)
{
	return &b->idx[j * (b->L.kR + 1) + k];
}

static int
vertex_table(builder *b, mv_stream *s)
{
	mv_table *t = mv_stream_add_table(s, "vertices", b->nv);

	if (!t)
		return 1;
	mv_table_add_num(t, "x");
	mv_table_add_num(t, "y");
	mv_table_add_num(t, "z");
	mv_table_add_word(t, "region");
	mv_table_add_num(t, "j");
	mv_table_add_num(t, "k");
	mv_table_add_num(t, "tree");
	mv_table_add_num(t, "node");
	b->x = mv_table_num(t, "x");
	b->y = mv_table_num(t, "y");
	b->z = mv_table_num(t, "z");
	b->vj = mv_table_num(t, "j");
	b->vk = mv_table_num(t, "k");
	b->vtree = mv_table_num(t, "tree");
	b->vnode = mv_table_num(t, "node");
	b->vregion = mv_table_word(t, "region");
	return !b->x || !b->y || !b->z || !b->vj || !b->vk || !b->vtree || !b->vnode || !b->vregion;
}

static int
link_table(builder *b, mv_stream *s, long nl)
{
	mv_table *t = mv_stream_add_table(s, "links", nl);

	if (!t)
		return 1;
	mv_table_add_num(t, "a");
	mv_table_add_num(t, "b");
	mv_table_add_word(t, "region");
	mv_table_add_word(t, "law");
	mv_table_add_num(t, "tmax");
	mv_table_add_num(t, "lscale");
	mv_table_add_word(t, "kind");
	mv_table_add_num(t, "tree");
	mv_table_add_num(t, "gen");
	b->la = mv_table_num(t, "a");
	b->lb = mv_table_num(t, "b");
	b->tmax = mv_table_num(t, "tmax");
	b->lscale = mv_table_num(t, "lscale");
	b->ltree = mv_table_num(t, "tree");
	b->lgen = mv_table_num(t, "gen");
	b->lregion = mv_table_word(t, "region");
	b->llaw = mv_table_word(t, "law");
	b->lkind = mv_table_word(t, "kind");
	return !b->la || !b->lb || !b->tmax || !b->lscale || !b->ltree || !b->lgen || !b->lregion ||
	       !b->llaw || !b->lkind;
}

/* Numbers the vertices: leaflet points k outer, j inner (ring row last),
 * then per tree the root and nodes 1..n-1. */
static int
number_vertices(builder *b)
{
	long N = b->L.N, kR = b->L.kR, j, k, kmin = kR;
	int t;

	b->idx = malloc((size_t)(N + 1) * (size_t)(kR + 1) * sizeof *b->idx);
	b->tree_base = malloc(MV_NTREES * sizeof *b->tree_base);
	if (!b->idx || !b->tree_base)
		return 1;
	for (j = 0; j < (N + 1) * (kR + 1); j++)
		b->idx[j] = -1;
	for (j = 1; j <= N; j++)
		if (mv_layout_kmin(&b->L, j) < kmin)
			kmin = mv_layout_kmin(&b->L, j);
	b->nv = 0;
	for (k = kmin; k <= kR; k++)
		for (j = 1; j <= N; j++)
			if (mv_layout_exists(&b->L, j, k))
				*at(b, j, k) = b->nv++;
	for (t = 0; t < MV_NTREES; t++) {
		b->tree_base[t] = b->nv;
		b->nv += b->tr[t].leaves;   /* root + n-1 nodes */
	}
	return 0;
}

static int
set_vertex(builder *b, long v, const double X[3], const char *region, long j, long k, long tree,
           long node)
{
	b->x[v] = X[0];
	b->y[v] = X[1];
	b->z[v] = X[2];
	b->vj[v] = (double)j;
	b->vk[v] = (double)k;
	b->vtree[v] = (double)tree;
	b->vnode[v] = (double)node;
	return mv_col_set(b->vregion, v, region);
}

/* Leaflet points: the ring, then X(j,k) = X(j,k+1) - (0,0,h) downward. */
static int
place_leaflets(builder *b, const double *rx, const double *ry, const double *rz)
{
	long N = b->L.N, kR = b->L.kR, j, k;
	double h = 0.5 * hypot(hypot(rx[0] - rx[1], ry[0] - ry[1]), rz[0] - rz[1]);

	for (j = 1; j <= N; j++) {
		double X[3] = {rx[j - 1], ry[j - 1], rz[j - 1]};
		if (set_vertex(b, *at(b, j, kR), X, MV_REGION_RING, j, kR, 0, 0))
			return 1;
		for (k = kR - 1; k >= mv_layout_kmin(&b->L, j); k--) {
			X[2] -= h;
			if (set_vertex(b, *at(b, j, k), X, j <= N / 2 ? MV_REGION_ANTERIOR : MV_REGION_POSTERIOR, j,
			               k, 0, 0))
				return 1;
		}
	}
	return 0;
}

static long
extreme_leaf(long node, long n, int right)
{
	while (node < n)
		node = 2 * node + right;
	return node - (n - 1);   /* leaf 1..n */
}

/* Vertex of heap node i of tree t (0 = the root, 1..n-1 the nodes). */
static long
tree_vertex(const builder *b, int t, long i)
{
	return b->tree_base[t] + i;
}

/* Papillary roots from root<t> parameters; nodes C_i = C_parent/2 +
 * (X(leftmost leaf) + X(rightmost leaf))/4. */
static int
place_trees(builder *b)
{
	int t;
	long i;

	for (t = 0; t < MV_NTREES; t++) {
		const mv_tree_info *tr = &b->tr[t];
		char key[16];
		const mv_param *root;
		snprintf(key, sizeof key, "root%d", t + 1);
		root = mv_params_find(b->p, key);
		if (set_vertex(b, tree_vertex(b, t, 0), root->v, MV_REGION_PAPILLARY, 0, 0, t + 1, 0))
			return 1;
		for (i = 1; i < tr->leaves; i++) {
			long par = tree_vertex(b, t, i / 2 ? i / 2 : 0);
			long jl = tr->first + extreme_leaf(i, tr->leaves, 0) - 1;
			long jr = tr->first + extreme_leaf(i, tr->leaves, 1) - 1;
			long vl = *at(b, jl, mv_layout_katt(&b->L, jl));
			long vr = *at(b, jr, mv_layout_katt(&b->L, jr));
			double X[3];
			X[0] = 0.5 * b->x[par] + 0.25 * b->x[vl] + 0.25 * b->x[vr];
			X[1] = 0.5 * b->y[par] + 0.25 * b->y[vl] + 0.25 * b->y[vr];
			X[2] = 0.5 * b->z[par] + 0.25 * b->z[vl] + 0.25 * b->z[vr];
			if (set_vertex(b, tree_vertex(b, t, i), X, MV_REGION_CHORDAE, 0, 0, t + 1, i))
				return 1;
		}
	}
	return 0;
}

/* Appends link a-b (or only counts, when the table is not yet made). */
static int
add_link(builder *b, long va, long vb, const char *region, const char *kind, double tmax,
         double lscale, long tree, long gen)
{
	long l = b->nl++;

	if (!b->la)
		return 0;
	b->la[l] = (double)va;
	b->lb[l] = (double)vb;
	b->tmax[l] = tmax;
	b->lscale[l] = lscale;
	b->ltree[l] = (double)tree;
	b->lgen[l] = (double)gen;
	return mv_col_set(b->lregion, l, region) || mv_col_set(b->llaw, l, "decreasing") ||
	       mv_col_set(b->lkind, l, kind);
}

/* Circumferential link owned by (j, k): mv-model(7) section 2 rules 1-4. */
static int
circ_link(builder *b, long j, long k, long va, long vb)
{
	const mv_params *p = b->p;
	long N = b->L.N, h = N / 2, ka = mv_layout_katt(&b->L, j);
	const char *reg = "edge_circ", *al = "alpha_edge", *aa = "a_edge";

	if (k >= h + 1 && k <= h + b->L.mr)
		reg = "hoop_circ", al = "alpha_hoops", aa = "a_hoops";
	else if (j >= 1 && j <= h - 1 && k >= ka && k <= h)
		reg = "ant_circ", al = "alpha_ant", aa = "a_ant";
	else if (j >= h + 1 && j <= N - 1 && k >= ka && k <= h)
		reg = "post_circ", al = "alpha_post", aa = "a_post";
	return add_link(b, va, vb, reg, "circ", mv_params_get(p, al) * b->tau * b->du,
	                mv_params_get(p, aa) * b->ell * b->du, 0, 0);
}

/* Radial link owned by (j, k). */
static int
radial_link(builder *b, long j, long k, long va, long vb)
{
	const mv_params *p = b->p;
	long h = b->L.N / 2;
	int ant = j <= h;
	const char *reg, *be, *bl;

	if (k < mv_layout_katt(&b->L, j))
		reg = "edge_rad", be = "beta_edge", bl = "b_edge";
	else if (k <= h)
		reg = ant ? "ant_rad" : "post_rad", be = ant ? "beta_ant" : "beta_post",
		bl = ant ? "b_ant" : "b_post";
	else
		reg = ant ? "ant_hoop_rad" : "post_hoop_rad", be = ant ? "beta_ant" : "beta_post",
		bl = "b_hoops";
	return add_link(b, va, vb, reg, "radial", mv_params_get(p, be) * b->tau * b->du,
	                mv_params_get(p, bl) * b->ell * b->du, 0, 0);
}

static const char *leaf_region[] = {"leaf_ant", "leaf_comm", "leaf_post"};
static const char *tree_region[] = {"tree_ant", "tree_comm", "tree_post"};

/* Tree t that owns column j's leaf, and the leaf's heap slot. */
static int
leaf_of(const builder *b, long j, long *slot)
{
	int t;

	for (t = 0; t < MV_NTREES; t++)
		if (j >= b->tr[t].first && j < b->tr[t].first + b->tr[t].leaves) {
			*slot = b->tr[t].leaves - 1 + (j - b->tr[t].first + 1);
			return t;
		}
	return -1;
}

static int
point_links(builder *b, long j, long k)
{
	long N = b->L.N, kR = b->L.kR, v = *at(b, j, k), jn, slot = 0;
	double g, c;
	int t;

	if (k == kR)
		return 0;   /* ring points: ring-ring pairs are not links */
	if (k == mv_layout_katt(&b->L, j)) {
		t = leaf_of(b, j, &slot);
		mv_mesh_tree_coeff(b->p, N, &b->tr[t], slot, &g, &c);
		if (add_link(b, v, tree_vertex(b, t, slot / 2), leaf_region[b->tr[t].kind], "leaf", g, c,
		             t + 1, 0))
			return 1;
	}
	if ((jn = mv_layout_neighbour(&b->L, j, k, +1)) && jn > j && circ_link(b, j, k, v, *at(b, jn, k)))
		return 1;
	if (jn == 1 && circ_link(b, j, k, *at(b, 1, k), v))   /* the wrap runs (1,k) -> (N,k) */
		return 1;
	if (mv_layout_exists(&b->L, j, k + 1) && radial_link(b, j, k, v, *at(b, j, k + 1)))
		return 1;
	return 0;
}

static int
tree_links(builder *b)
{
	long N = b->L.N, i;
	double g, c;
	int t;

	for (t = 0; t < MV_NTREES; t++) {
		const mv_tree_info *tr = &b->tr[t];
		long l = ilog2(tr->leaves);
		for (i = 1; i < tr->leaves; i++) {
			mv_mesh_tree_coeff(b->p, N, tr, i, &g, &c);
			if (add_link(b, tree_vertex(b, t, i / 2), tree_vertex(b, t, i),
			             tree_region[tr->kind], "tree", g, c, t + 1, l - ilog2(i)))
				return 1;
		}
	}
	return 0;
}

/* All links in the order of mv-model(7) section 7.8: per leaflet point in vertex
 * order its leaf link, circumferential, radial; then the trees. */
static int
all_links(builder *b)
{
	long N = b->L.N, v, j, k;
	long *vj = malloc((size_t)b->nv * sizeof *vj), *vk = malloc((size_t)b->nv * sizeof *vk);
	int rc = 0;

	if (!vj || !vk) {
		free(vj);
		free(vk);
		return 1;
	}
	for (v = 0; v < b->nv; v++)
		vj[v] = 0;
	for (j = 1; j <= N; j++)
		for (k = 1; k <= b->L.kR; k++)
			if (*at(b, j, k) >= 0) {
				vj[*at(b, j, k)] = j;
				vk[*at(b, j, k)] = k;
			}
	b->nl = 0;
	for (v = 0; v < b->nv && !rc; v++)
		if (vj[v])
			rc = point_links(b, vj[v], vk[v]);
	free(vj);
	free(vk);
	return rc || tree_links(b);
}

static int
check_inputs(const mv_stream *ring, const mv_params *p, const double **rx, const double **ry,
             const double **rz, long *N, mv_err *e)
{
	mv_table *vt = mv_stream_table(ring, "vertices");
	mv_col *reg = mv_table_word(vt, "region");
	long i;
	int t;

	if (mv_meta_long(ring, "N", N, e))
		return mv_err_prefix(e, "ring stream");
	if (*N < 32 || !mv_opt_is_pow2(*N))
		return mv_err_set(e, "N = %ld: the mesh needs a power of two >= 32", *N);
	if (vt->n != *N)
		return mv_err_set(e, "ring stream has %ld vertices, but N = %ld", vt->n, *N);
	for (i = 0; i < vt->n; i++)
		if (!reg || strcmp(mv_col_str(reg, i), MV_REGION_RING)) {
			char row[96];
			return mv_err_set(e, "%s: region '%s', expected a ring stream (region ring)",
			                  mv_table_row(vt, i, row, sizeof row), reg ? mv_col_str(reg, i) : "");
		}
	for (t = 1; t <= MV_NTREES; t++) {
		char key[16];
		const mv_param *q;
		snprintf(key, sizeof key, "root%d", t);
		if (!(q = mv_params_find(p, key)) || q->n != 3)
			return mv_err_set(e, "parameter %s: expected x y z", key);
	}
	if (check_edge_rows(mv_params_get(p, "edge_rows"), *N, "parameter edge_rows", e))
		return 1;
	*rx = mv_table_num(vt, "x");
	*ry = mv_table_num(vt, "y");
	*rz = mv_table_num(vt, "z");
	return 0;
}

static void
copy_meta(const mv_stream *from, mv_stream *to)
{
	int i;

	for (i = 0; i < from->nmeta; i++)
		mv_meta_set(to, from->meta[i].key, "%s", from->meta[i].val);
	for (i = 0; i < from->ncomment; i++)
		mv_stream_comment(to, from->comment[i]);
}

int
mv_mesh_build(const mv_stream *ring, const mv_params *p, mv_stream **out, mv_err *e)
{
	builder b;
	const double *rx = NULL, *ry = NULL, *rz = NULL;
	mv_stream *s = NULL;
	long N;
	int rc = 1;

	*out = NULL;
	memset(&b, 0, sizeof b);
	if (check_inputs(ring, p, &rx, &ry, &rz, &N, e))
		return 1;
	b.p = p;
	mv_layout_init(&b.L, N, (long)mv_params_get(p, "edge_rows"));
	mv_mesh_trees(N, b.tr);
	b.tau = mv_mesh_tau(p);
	b.ell = mv_params_get(p, "ell");
	b.du = 1.0 / (double)N;
	if (!(s = mv_stream_new()) || number_vertices(&b) || vertex_table(&b, s) ||
	    place_leaflets(&b, rx, ry, rz) || place_trees(&b) || all_links(&b) ||
	    link_table(&b, s, b.nl) || all_links(&b)) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	copy_meta(ring, s);
	mv_meta_set_double(s, "du", b.du);
	mv_meta_set_double(s, "tau", b.tau);
	mv_meta_set_double(s, "ell", b.ell);
	mv_meta_set(s, "params", "%s", p->source);
	if (b.L.me != rule_rows(N))
		mv_meta_set(s, "edge_rows", "%ld", b.L.me);
	*out = s;
	s = NULL;
	rc = 0;
done:
	mv_stream_free(s);
	free(b.idx);
	free(b.tree_base);
	return rc;
}

int
mv_mesh_rebuild(const mv_stream *s, long N, const mv_params *p, mv_stream **out, mv_err *e)
{
	mv_ring_opts ro;
	mv_stream *ring = NULL;
	int rc;

	mv_ring_defaults(&ro);
	ro.N = N;
	if (mv_meta_double(s, "radius", &ro.radius, e) || mv_meta_double(s, "dip", &ro.dip, e) ||
	    mv_meta_double(s, "anterior_angle", &ro.anterior, e))
		return 1;
	rc = mv_ring_build(&ro, &ring, e) || mv_mesh_build(ring, p, out, e);
	mv_stream_free(ring);
	return rc;
}

/* 1 unless the number columns name of table sec agree exactly in a and b. */
static int
same_column(const mv_stream *a, const mv_stream *b, const char *sec, const char *name)
{
	const mv_table *ta = mv_stream_table(a, sec), *tb = mv_stream_table(b, sec);
	const double *ca = ta ? mv_table_num(ta, name) : NULL, *cb = tb ? mv_table_num(tb, name) : NULL;
	long i;

	if (!ca || !cb || ta->n != tb->n)
		return 0;
	for (i = 0; i < ta->n; i++)
		if (ca[i] != cb[i])
			return 0;
	return 1;
}

int
mv_mesh_same_coeffs(const mv_stream *a, const mv_stream *b)
{
	return same_column(a, b, "links", "tmax") && same_column(a, b, "links", "lscale");
}

int
mv_mesh_same_links(const mv_stream *a, const mv_stream *b)
{
	const mv_table *va = mv_stream_table(a, "vertices"), *vb = mv_stream_table(b, "vertices");

	return va && vb && va->n == vb->n && same_column(a, b, "links", "a") &&
	       same_column(a, b, "links", "b");
}
