# The library's layering as the compiler sees it: every public header
# (those mv.h includes) compiles on its own and twice over (its guard);
# every other header in lib/ says it is private and mv.h does not include
# it; no .c in lib/ includes the umbrella mv.h; every module lives in one
# of the layer folders of mv-intro(7)'s table and includes only headers of
# its own folder and of the folders that table's "may use" column names.
# $MVCC and $MVCFLAGS are the build's (make check passes them).
. tests/cli/lib.sh
: "${MVCC:=cc}" "${MVCFLAGS:=-std=c11 -D_XOPEN_SOURCE=700 -Wall -Wextra -Werror -I/usr/include/suitesparse -Ilib -fopenmp}"
pub=$(sed -n 's/^#include "\(.*\)"$/\1/p' lib/mv.h)
for h in $pub; do
	printf '#include "%s"\n#include "%s"\nint mv_header_test_(void);\n' "$h" "$h" >$T/h.c
	check "lib/$h compiles alone" sh -c "$MVCC $MVCFLAGS -fsyntax-only $T/h.c 2>$T/h.err || { head -3 $T/h.err; exit 1; }"
done
for f in lib/*/*.h; do
	h=${f#lib/}
	case " $(echo $pub) " in *" $h "*) continue ;; esac
	check "$f is private: its first comment says so" sh -c "head -5 $f | grep -q 'private'"
done
check "no .c in lib/ includes mv.h" sh -c "! grep -l '#include \"mv.h\"' lib/*/*.c"
check "lib/ holds only mv.h and the layer folders" sh -c "[ \"\$(ls lib/*.[ch])\" = lib/mv.h ]"

# the may-use table: mv-intro(7)'s layer entries (".It folder", then a
# line "...; may use: a, b." or "may use: nothing ...")
mayuse() {
	awk '/^\.\\" layers:/ { on = 1; next }
	     on && /^\.El/ { exit }
	     on && /^\.It / { d = $2; next }
	     on && d && /may use: / { u = $0; sub(/.*may use: /, "", u); sub(/\.$/, "", u);
	                              gsub(/,/, "", u); if (u ~ /^nothing/) u = ""; print d, u; d = "" }' man/mv-intro.7
}
table=$(mayuse)
check "mv-intro(7) has the layer table (9 folders)" [ "$(echo "$table" | wc -l)" -eq 9 ]
folders=$(echo "$table" | awk '{ print $1 }')
for d in lib/*/; do
	d=${d#lib/}; d=${d%/}
	check "lib/$d is a layer of mv-intro(7)'s table" sh -c "echo '$folders' | grep -qx '$d'"
done
allowed() { echo "$table" | awk -v d="$1" '$1 == d { $1 = ""; print }'; }
# violations ROOT: every include under ROOT/lib/*/ outside its folder's row
violations() {
	for f in "$1"/lib/*/*.c "$1"/lib/*/*.h; do
		d=${f#"$1"/lib/}; d=${d%%/*}
		ok=" $d $(allowed "$d") "
		for h in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$f"); do
			case $h in
			*/*) case $ok in *" ${h%%/*} "*) ;; *) echo "${f#"$1"/}:$h" ;; esac ;;
			*) echo "${f#"$1"/}:$h(no folder)" ;;
			esac
		done
	done
}
bad=$(violations . | tr '\n' ' ')
check "every include is of the module's folder or one it may use: $bad" [ -z "$bad" ]
# the check itself fails on an include against the table: a fluid module
# that includes the tuner, and an include without its folder
mkdir -p $T/neg && cp -R lib $T/neg/
f=$(cd $T/neg && ls lib/fluid/*.c | head -1)
{ echo '#include "tune/tune.h"'; echo '#include "grid.h"'; cat "lib/${f#lib/}"; } >$T/neg/$f
neg=$(violations $T/neg | wc -l)
check "the check finds fluid -> tune and a folderless include ($neg found)" [ "$neg" -eq 2 ]
