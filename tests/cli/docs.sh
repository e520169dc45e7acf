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
# what mandoc -Tlint does not see (make lint-man runs it too): ".Fl -tangent 1"
# renders "--tangent -1"; groff (man -l) runs a -column list's cells together
# or past the line where mandoc wraps them (skipped without groff)
python3 scripts/lint-man.py man/*.1 man/*.5 man/*.7 >"$T/render" 2>"$T/render.err"
check "no page renders a number as a flag, nor differently in groff and mandoc$(cat "$T/render.err" | sed 's/^/ (/;s/$/)/')" \
	sh -c "[ ! -s '$T/render' ] || { head -3 '$T/render'; exit 1; }"
# the checker itself: each kind of error it is for is found
printf '.Dd May 1, 2026\n.Dt T 1\n.Os\n.Sh NAME\n.Nm t\n.Nd t\n.Sh DESCRIPTION\n.Pq Fl \\-tangent 1\n' >"$T/flag.1"
python3 scripts/lint-man.py "$T/flag.1" >"$T/r1" 2>/dev/null
check "lint-man finds .Fl -tangent 1" grep -q 'flag.1:8: Fl 1 renders as -1' "$T/r1"
if command -v groff >/dev/null 2>&1; then
	printf '.Dd May 1, 2026\n.Dt T 1\n.Os\n.Sh NAME\n.Nm t\n.Nd t\n.Sh DESCRIPTION\n.Bl -column "ab" "cd" "ef" -offset indent\n.It ant_rad , post_rad Ta beta_ant, beta_post Ta b_ant, b_post\n.El\n' >"$T/col.1"
	python3 scripts/lint-man.py "$T/col.1" >"$T/r2" 2>/dev/null
	check "lint-man finds a -column cell wider than its column" grep -q 'col.1: groff and mandoc differ' "$T/r2"
fi
# mv-ibsim(1) -s names every shipped scene (it listed four of eight)
for sc in data/scenes/*.scene; do
	n=$(basename "$sc" .scene | sed 's/-/\\\\-/g')
	check "mv-ibsim(1) -s names the scene $(basename "$sc" .scene)" \
		sh -c "sed -n '/^\.It Fl s Ar scene/,/^\.It /p' man/mv-ibsim.1 | grep -q '[ ,]$n[ ,;]'"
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
# a whole beat of make demo takes as long in scripts/demo as in the README
d=$(sed -n 's/.*DEMO_T=0.8 runs a whole beat, about \([0-9]*\) minutes.*/\1/p' scripts/demo)
r=$(tr '\n' ' ' <README | sed -n 's/.*DEMO_T=0.8` runs a whole beat instead (about \([0-9]*\) minutes).*/\1/p')
check "a whole beat of make demo: the same minutes in scripts/demo ($d) and README ($r)" [ -n "$d" -a "$d" = "$r" ]
# the paper's first author is Alexander D. Kaiser
check "no page or README names the first author D. M. or D. A. Kaiser" \
	sh -c "! grep -n 'D\. [AM]\. Kaiser' man/*.[157] README"
# the model's reference is in the project: nothing cites the developers' notes
check "no source, page or data file cites MODEL.md or IB.md" \
	sh -c "! grep -rlI --exclude-dir=work 'MODEL\.md\|IB\.md' lib cmd man data tests scripts bench README | grep -v '^tests/cli/docs.sh$'"
