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
