/* stream.h: the mv stream (mv-format(5)) in memory: comments, metadata
 * and counted tables of named columns.
 *
 * A table ("vertices", "links", ...) has n rows and named columns.  A
 * column holds numbers (double) or words (lowercase names such as a region
 * or a law, stored as codes into the column's dictionary).  Unknown
 * metadata, columns and comments pass through a read/write cycle.
 */
#ifndef MV_STREAM_H
#define MV_STREAM_H

#include <stdio.h>

#include "base/err.h"

/* The stream format's major version (mv-format(5)): a reader refuses a
 * newer one. */
#define MV_FORMAT_MAJOR 1

typedef struct {
	char *name;
	int is_word;
	double *num;     /* n numbers (number columns) */
	int *code;       /* n codes into dict, -1 unset (word columns) */
	char **dict;
	int ndict, dictcap;
	int *hash;       /* open addressing into dict, -1 empty */
	int hashcap;
} mv_col;

typedef struct {
	char *name;
	long n, cap;
	int ncol;
	mv_col *col;
	long *line;   /* input line of each row as read; NULL when built or resized */
} mv_table;

typedef struct {
	char *key, *val;
} mv_meta;

typedef struct {
	char **comment;
	int ncomment;
	mv_meta *meta;
	int nmeta;
	mv_table **tab;
	int ntab;
} mv_stream;

/* The regions a valve's vertices and links belong to (mv-format(5),
 * the region column): the words the programs write and look for. */
#define MV_REGION_RING "ring"
#define MV_REGION_ANTERIOR "anterior"
#define MV_REGION_POSTERIOR "posterior"
#define MV_REGION_CHORDAE "chordae"
#define MV_REGION_PAPILLARY "papillary"
#define MV_REGION_NET_PREFIX "net_"   /* the partition's net: net_ring, net_ray, net_grid */
#define MV_REGION_NET_RING "net_ring"
#define MV_REGION_NET_RAY "net_ray"
#define MV_REGION_NET_GRID "net_grid"
/* 1 if region is one of the net's (MV_REGION_NET_PREFIX). */
int mv_region_is_net(const char *region);

/* The reader's bound on vertex positions, cm (10 km: any valve, and far
 * from overflow in a difference or a sum of squares). */
#define MV_STREAM_MAXCOORD 1e6

mv_stream *mv_stream_new(void);
void mv_stream_free(mv_stream *s);

/* Reads one stream from f (name is used in messages, e.g. "<stdin>").
 * Returns 0 and sets *out; -1 at end of input before any "mv" line (for
 * readers of concatenated streams); 1 on error with e set to
 * "name:line: section: what". */
int mv_stream_read(mv_stream **out, FILE *f, const char *name, mv_err *e);
/* path NULL or "-" reads stdin.  End of input is an error here. */
int mv_stream_read_path(mv_stream **out, const char *path, mv_err *e);
/* Writes s; provenance (may be NULL) is appended as a comment line. */
int mv_stream_write(const mv_stream *s, FILE *f, const char *provenance, mv_err *e);

void mv_stream_comment(mv_stream *s, const char *text);

/* Metadata. */
const char *mv_meta_get(const mv_stream *s, const char *key);
int mv_meta_set(mv_stream *s, const char *key, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
int mv_meta_set_double(mv_stream *s, const char *key, double v);
/* Numeric metadata: 0 ok; 1 with "metadata KEY: ..." when missing or bad. */
int mv_meta_double(const mv_stream *s, const char *key, double *v, mv_err *e);
int mv_meta_long(const mv_stream *s, const char *key, long *v, mv_err *e);
/* The same, *v = dflt when the key is absent (a bad value is still an error). */
int mv_meta_double_or(const mv_stream *s, const char *key, double dflt, double *v, mv_err *e);

/* Tables. */
mv_table *mv_stream_table(const mv_stream *s, const char *name);
/* Adds an empty table (replacing one of that name) with n rows. */
mv_table *mv_stream_add_table(mv_stream *s, const char *name, long n);
void mv_stream_remove_table(mv_stream *s, const char *name);
int mv_table_col(const mv_table *t, const char *name);        /* -1 if none */
/* Add a column (or return the existing one); new cells 0 / unset. */
int mv_table_add_num(mv_table *t, const char *name);
int mv_table_add_word(mv_table *t, const char *name);
double *mv_table_num(const mv_table *t, const char *name);     /* NULL if none */
mv_col *mv_table_word(const mv_table *t, const char *name);    /* NULL if none */
/* Change the row count, keeping rows; new cells 0 / unset.  0 or 1. */
int mv_table_resize(mv_table *t, long n);
/* "NAME row R (line L)": how every message names a row, R from 1 and the
 * input line where the table was read; into buf, which it returns. */
const char *mv_table_row(const mv_table *t, long row, char *buf, size_t size);
/* Word columns. */
int mv_col_intern(mv_col *c, const char *w);                   /* -1 on OOM */
int mv_col_find(const mv_col *c, const char *w);               /* -1 if none */
const char *mv_col_str(const mv_col *c, long row);             /* "" unset */
int mv_col_set(mv_col *c, long row, const char *w);
/* 1 if w is a valid word: [a-z][a-z0-9_]*. */
int mv_word_ok(const char *w);

/* Keeps the vertices with keep[i] (in order) and the links and targets
 * whose vertices all stay, renumbered; *dropped_links: links dropped. */
int mv_stream_keep_vertices(mv_stream *s, const unsigned char *keep, long *dropped_links,
                            mv_err *e);

#endif
