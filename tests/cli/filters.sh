# Filters that accepted what they should refuse (issue 29, points 10-12):
# a stage's own output fed back, a partition box inside the ring, links,
# targets and metadata that would count twice, and mv-info passing what
# the later stages refuse.  Each: one message naming the line, exit 1,
# empty stdout.
. tests/cli/lib.sh
B=$MVBIN

"$B/mv-ring" -N 32 >"$T/ring.mv"
"$B/mv-mesh" <"$T/ring.mv" >"$T/mesh.mv"
"$B/mv-equilibrium" -q "$T/mesh.mv" >"$T/eq.mv"
"$B/mv-constitute" -q "$T/eq.mv" >"$T/un.mv"

# --- 10. mv-constitute's own output: the loaded valve taken twice ---
cp "$T/un.mv" "$T/in"
expect_fail "mv-constitute refuses its own output (rest lengths)" 1 \
	"^mv-constitute: links: column rest: the stream already has rest lengths \(the output of mv-constitute\?\)" \
	"$B/mv-constitute" -q
expect_fail "... with --no-relax too" 1 "^mv-constitute: links: column rest: the stream already has rest lengths" \
	"$B/mv-constitute" -q --no-relax
"$B/mv-remesh" <"$T/un.mv" >"$T/r.mv" 2>/dev/null
cp "$T/r.mv" "$T/in"
expect_fail "... and mv-remesh's stream of it" 1 "^mv-constitute: links: column rest: the stream already has" \
	"$B/mv-constitute" -q

# --- 11. a partition box that cuts the ring (radius 2.19 cm) ---
cp "$T/r.mv" "$T/in"
expect_fail "mv-thicken --partition --box 1 is refused: the ring is outside" 1 \
	'^mv-thicken: partition: box 1 cm: ring vertex j 1 at \([-0-9.e]+, [-0-9.e]+\) cm is outside it: expected a half-width larger than the ring \(radius 2\.18852 cm\)' \
	"$B/mv-thicken" -q --partition --box 1
expect_fail "--box 2.1: one ring vertex outside is enough" 1 "^mv-thicken: partition: box 2.1 cm: ring vertex" \
	"$B/mv-thicken" -q --partition --box 2.1
rm -f "$T/in"
"$B/mv-thicken" -q --partition --box 2.5 "$T/r.mv" >"$T/th.mv"
check "--box 2.5 (around the ring) still builds" [ $? -eq 0 -a -s "$T/th.mv" ]

# --- 12. what would count twice, in the reader every stage uses ---
two='mv 1\nvertices 3 x y z region\n0 0 0 ring\n1 0 0 ring\n0 1 0 ring\n'
printf "$two"'links 2 a b region law kappa rest\n0 1 ring linear 1 1\n2 2 ring linear 1 0\nend\n' >"$T/in"
expect_fail "a self-link is refused at its line (even a linear one of rest 0)" 1 \
	'^mv-info: <stdin>:8: links: link from vertex 2 to itself: expected two vertices' "$B/mv-info" -q
printf "$two"'links 3 a b region law kappa rest\n0 1 ring linear 1 1\n1 2 ring linear 1 1\n1 0 ring linear 2 1\nend\n' >"$T/in"
expect_fail "a pair linked twice (either way round) is refused, naming both lines" 1 \
	'^mv-info: <stdin>:9: links: vertices 1 and 0 are already linked \(row 1, line 7\): expected one link per pair' \
	"$B/mv-info" -q
printf "$two"'targets 2 vertex k eta\n2 1 0\n2 5 0\nend\n' >"$T/in"
expect_fail "a vertex with two targets is refused" 1 \
	'^mv-info: <stdin>:8: targets: vertex 2 already has a target \(row 1, line 7\): expected one target per vertex' \
	"$B/mv-info" -q
printf 'mv 1\nN 32\ntau 1\nN 64\nvertices 1 x y z region\n0 0 0 ring\nend\n' >"$T/in"
expect_fail "a metadata key given twice is refused (the last won)" 1 \
	"^mv-info: <stdin>:4: metadata 'N' given twice \(first '32', then '64'\)" "$B/mv-info" -q
awk '/^links /{s=1} s && /^[0-9]/ && !d {print; d=1} {print}' "$T/mesh.mv" >"$T/in"
expect_fail "mv-equilibrium refuses a doubled link of the mesh" 1 "^mv-equilibrium: <stdin>:[0-9]+: links: vertices .* already linked" \
	"$B/mv-equilibrium" -q

# mv-info validates what the later stages enforce: laws and targets
printf "$two"'links 1 a b region law kappa rest\n0 1 ring bogus 1 1\nend\n' >"$T/in"
expect_fail "mv-info -q: law bogus is refused, as mv-equilibrium does" 1 \
	"^mv-info: links row 1 \(line 7\): unknown law 'bogus'" "$B/mv-info" -q
awk '/^links /{s=1; print; next} s && !d {$4 = "bogus"; d = 1} {print}' "$T/mesh.mv" >"$T/in"
expect_fail "... on the mesh, as mv-equilibrium does" 1 "^mv-info: links row 1 \(line [0-9]+\): unknown law 'bogus'" \
	"$B/mv-info" -q
expect_fail "... mv-equilibrium's message" 1 "^mv-equilibrium: links row 1 \(line [0-9]+\): unknown law 'bogus'" \
	"$B/mv-equilibrium" -q
awk '/^links /{s=1; print; next} s && !d {$5 = -$5; d = 1} {print}' "$T/mesh.mv" >"$T/in"
expect_fail "mv-info -q: a negative tmax is refused" 1 \
	'^mv-info: links row 1 \(line [0-9]+\): law decreasing needs a finite positive tmax' "$B/mv-info" -q
expect_fail "mv-info (the report) too" 1 '^mv-info: links row 1 \(line [0-9]+\): law decreasing needs' "$B/mv-info"
printf "$two"'targets 1 vertex k eta\n2 -1 0\nend\n' >"$T/in"
expect_fail "mv-info -q: a negative target stiffness is refused, as mv-ibsim does" 1 \
	'^mv-info: targets row 1 \(line 7\): need a vertex in 0\.\.2 and k, eta >= 0' "$B/mv-info" -q
rm -f "$T/in"
for f in ring mesh eq un r th; do
	"$B/mv-info" -q "$T/$f.mv"
	check "mv-info -q passes the pipeline's $f stream" [ $? -eq 0 ]
done

# --- 14. messages that misled ---
expect_fail "mv-flux --period -1 is refused" 2 '^mv-flux: --period -1: expected a number > 0 \(s\)$' "$B/mv-flux" --period -1
check "... with one complaint, not also one about --slices, which was not given ($(head -2 "$T/err" | tail -1))" \
	sh -c "[ \$(wc -l <'$T/err') -eq 2 ] && ! grep -q slices '$T/err'"
awk 'BEGIN { print "# step t dp Q"; for (i = 0; i < 4; i++) printf "%d %.10g 1 %g\n", i, i * 0.1, (i < 2) ? 5 : -5 }' >"$T/q4"
head -3 "$T/q4" >"$T/in"
expect_fail "mv-flux --wav on 2 rows names rows, not spline knots" 1 \
	'^mv-flux: sound: 2 rows of flow: expected at least 3 \(a cubic spline through them\)' \
	"$B/mv-flux" --period 0.1 --wav "$T/s.wav"
awk '!/^#/ && $1 == 2 { $2 = "0.0089660820790000005" } { print }' "$T/q4" >"$T/in"
expect_fail "mv-flux names times with the series' digits, not 17" 1 \
	'^mv-flux: <stdin>:4: time 0\.008966082079 does not follow 0\.1: times must increase$' "$B/mv-flux"
rm -f "$T/in"
expect_fail "mv-ibsim -s /dev/null: a device, not 'a directory?'" 1 \
	'^mv-ibsim: /dev/null: a device: expected a regular file \(a scene\)$' "$B/mv-ibsim" -s /dev/null
expect_fail "mv-ibsim -S n=-4: n must be at least 4, said so" 1 \
	"^mv-ibsim: --set: n: expected a whole number >= 4, got '-4'" "$B/mv-ibsim" -s duct -S n=-4 --steps 1
"$B/mv-ibsim" -q -j1 -s duct -S n=8,8,8 -S t_end=0.1 --checkpoint-every 2 --checkpoint "$T/d.ckpt" >/dev/null
expect_fail "a restart at or past t_end: a message and exit 1, not 0 steps in silence" 1 \
	'^mv-ibsim: the checkpoint is at t = 0\.1 s, t_end 0\.1 s: nothing to run \(a later end: --set t_end=T\)' \
	"$B/mv-ibsim" -q -j1 -s duct -S n=8,8,8 -S t_end=0.1 --restart "$T/d.ckpt"
sed 's/^N 32$/N 32.5/' "$T/mesh.mv" >"$T/in"
expect_fail "mv-equilibrium: metadata N 32.5 is the stream's fault, not --nested's (not given)" 1 \
	"^mv-equilibrium: metadata: N: expected a whole number, got '32\.5'$" "$B/mv-equilibrium" -q
expect_fail "... with --nested given, --nested is named" 1 "^mv-equilibrium: --nested: metadata: N" \
	"$B/mv-equilibrium" -q --nested 32
cp "$T/mesh.mv" "$T/in"
expect_fail "mv-constitute on mv-mesh's stream: not blamed on --tangent" 1 \
	"^mv-constitute: expected the loaded valve of mv-equilibrium, which records its design pressure \(a stream of mv-mesh\?\)" \
	"$B/mv-constitute" -q
rm -f "$T/in"
# the chamber's step 0: a zero flux is 0, not -0
"$B/mv-remesh" -q --dx 0.375 <"$T/un.mv" | "$B/mv-thicken" -q --partition >"$T/v.mv"
"$B/mv-pressure" --scenario normal --coefficients >"$T/drive.txt"
"$B/mv-ibsim" -q -j1 --scene chamber --set n=16,16,32 --drive "$T/drive.txt" --steps 1 "$T/v.mv" >"$T/f"
check "chamber step 0: no field is -0 ($(grep '^0 ' "$T/f"))" \
	sh -c "grep -q '^0 0 ' '$T/f' && ! grep '^0 ' '$T/f' | grep -Eq '(^| )-0( |$)'"

# --- 15. a wrong MV_DATA is an error naming it, no fall back (mv-intro(7)) ---
expect_fail "MV_DATA without the scene: refused, not the shipped scene" 1 \
	"^mv-ibsim: scene 'duct': $T/nowhere/scenes/duct.scene: not found \(MV_DATA is set\)" \
	env MV_DATA="$T/nowhere" "$B/mv-ibsim" -q -s duct --steps 1
expect_fail "MV_DATA without params/default.txt: mv-mesh refuses too" 1 "$T/nowhere/params/default.txt: not found \(MV_DATA is set\)" \
	sh -c "'$B/mv-ring' -N 32 | MV_DATA='$T/nowhere' '$B/mv-mesh'"
"$B/mv-ibsim" -q -j1 -s ellipse2d --steps 0 >"$T/e"
check "the dt note of kindless links says 'its links', not 'its links links'" \
	sh -c "grep -q '^# dt estimate limited at vertex [0-9]*: .* from its links$' '$T/e' && ! grep -q 'links links' '$T/e'"
