# Documentation: every page passes mandoc -Tlint; every long option of a
# program's --help is in its man page and every option in the page is in
# --help; README names every program.
. tests/cli/lib.sh
optional "command -v mandoc" mandoc &&
for page in man/*.1 man/*.5 man/*.7; do
	mandoc -Tlint -W warning "$page" >"$T/lint" 2>&1
	check "mandoc -Tlint $page is clean" [ ! -s "$T/lint" ]
	# several options in one Fl render as --a -0 ---b -0: one Fl each
	check "$page renders no option as ---name" sh -c "! mandoc -Tascii $page | col -b | grep -q -- ' ---[a-z]'"
done
for src in cmd/mv-*.c; do
	p=$(basename "$src" .c)
	page=man/$p.1
	check "$p has a man page" [ -f "$page" ]
	[ -f "$page" ] || continue
	"$MVBIN/$p" --help >"$T/help" 2>&1
	grep -o -- '--[a-z][a-z0-9-]*' "$T/help" | sort -u >"$T/hopts"
	# options in the page: "Fl \-name" or "Fl -name" (mdoc)
	grep -o 'Fl \\\{0,1\}-[a-z][a-z0-9-]*' "$page" | sed 's/Fl \\\{0,1\}/-/' | sort -u >"$T/mopts"
	missing=$(comm -23 "$T/hopts" "$T/mopts" | tr '\n' ' ')
	extra=$(comm -13 "$T/hopts" "$T/mopts" | tr '\n' ' ')
	check "$p: every --help option is in $page (missing: $missing)" [ -z "$missing" ]
	check "$p: every option in $page is in --help (extra: $extra)" [ -z "$extra" ]
	grep -q "^$p " "$page" 2>/dev/null
	nd=$(sed -n '/^\.Nd /{s/^\.Nd //;p;q}' "$page")
	grep -qF "$nd" "$T/help"
	check "$p: --help shows the man page's one-line purpose ($nd)" [ $? -eq 0 ]
	grep -q -- "$p" README
	check "README mentions $p" [ $? -eq 0 ]
done
# the paper's first author is Alexander D. Kaiser
check "no page or README names the first author D. M. or D. A. Kaiser" \
	sh -c "! grep -n 'D\. [AM]\. Kaiser' man/*.[157] README"
# the model's reference is in the project: nothing cites the developers' notes
check "no source, page or data file cites MODEL.md or IB.md" \
	sh -c "! grep -rlI 'MODEL\.md\|IB\.md' lib cmd man data tests scripts bench README | grep -v '^tests/cli/docs.sh$'"
