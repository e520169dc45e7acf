/* tunejson.h: the tuning session as JSON, the page's view of it (the
 * answers of mv-tune's API, mv-tune(1)). */
#ifndef MV_TUNEJSON_H
#define MV_TUNEJSON_H

#include "base/err.h"
#include "stream/stream.h"
#include "base/json.h"
#include "tune/judge.h"
#include "tune/tune.h"

/* {"rev", "N", "pressure" (mmHg), "undo", "redo", "params": [{"key",
 * "v": [...]}...], "solve": {...}, "judge": {...}} without the braces'
 * neighbours: the caller places it. */
void mv_tunejson_state(mv_json *j, const mv_tune *t, const mv_judge *jd);
/* The judgement of a valve (judge.h) as an object. */
void mv_tunejson_judge(mv_json *j, const mv_judge *jd);
/* A valve for drawing: {"x": [x y z ...], "j", "k", "vreg" (codes into
 * "vregions"), "a", "b", "lreg" (codes into "lregions"), "tension", and
 * "strain" where the stream has it}.  0, or 1 with e when s lacks a
 * column. */
int mv_tunejson_valve(mv_json *j, const mv_stream *s, mv_err *e);

#endif
