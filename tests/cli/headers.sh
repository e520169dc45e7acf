# The library's layering as the compiler sees it: every public header
# (those mv.h includes) compiles on its own and twice over (its guard);
# every other header in lib/ says it is private and mv.h does not include
# it; no .c in lib/ includes the umbrella mv.h.  $MVCC and $MVCFLAGS are
# the build's (make check passes them).
. tests/cli/lib.sh
: "${MVCC:=cc}" "${MVCFLAGS:=-std=c11 -D_XOPEN_SOURCE=700 -Wall -Wextra -Werror -I/usr/include/suitesparse -Ilib -fopenmp}"
pub=$(sed -n 's/^#include "\(.*\)"$/\1/p' lib/mv.h)
for h in $pub; do
	printf '#include "%s"\n#include "%s"\nint mv_header_test_(void);\n' "$h" "$h" >$T/h.c
	check "lib/$h compiles alone" sh -c "$MVCC $MVCFLAGS -fsyntax-only $T/h.c 2>$T/h.err || { head -3 $T/h.err; exit 1; }"
done
for f in lib/*.h; do
	h=${f#lib/}
	[ "$h" = mv.h ] && continue
	case " $(echo $pub) " in *" $h "*) continue ;; esac
	check "$f is private: its first comment says so" sh -c "head -5 $f | grep -q 'private'"
done
check "no .c in lib/ includes mv.h" sh -c "! grep -l '#include \"mv.h\"' lib/*.c"
# the layers: a module includes only headers of its own layer or one
# mv.h lists before it (its layers are the runs of includes between the
# comment lines; the private headers are their modules' own)
layers=$(awk '/^\/\* / && seen { n++ } /^#include "/ { seen = 1; gsub(/"/, "", $2); print n + 0, $2 }' lib/mv.h)
rank() { echo "$layers" | awk -v h="$1" '$2 == h { print $1 }'; }
bad=
for f in lib/*.c lib/*.h; do
	m=$(basename "$f"); m=${m%.*}
	[ "$m" = mv ] && continue
	r=$(rank "$m.h")
	[ -n "$r" ] || continue
	for h in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$f"); do
		hr=$(rank "$h")
		[ -n "$hr" ] && [ "$hr" -gt "$r" ] && bad="$bad $f:$h"
	done
done
check "every module includes only headers of its layer and those below (mv.h's layers):$bad" [ -z "$bad" ]
