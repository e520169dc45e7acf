# mv-fit: the adjoint gradient (Taylor test, central differences), the
# recovery of perturbed coefficients from the default loaded valve at
# N = 32, the Hessian's word on coefficients the geometry cannot tell
# apart, a design goal, bad input.
. tests/cli/lib.sh
B=$MVBIN
"$B/mv-ring" -N 32 | "$B/mv-mesh" | "$B/mv-equilibrium" -q >$T/eq.mv ||
	nok "fit: the default loaded valve could not be made"

# largest distance between the vertices of two streams (cm)
maxdist() {
	awk 'FNR == 1 { f++ } /^vertices/ { v = 1; next } /^links/ { v = 0 }
	     v && f == 1 { x[++n] = $1; y[n] = $2; z[n] = $3 }
	     v && f == 2 { i++; d = sqrt(($1 - x[i])^2 + ($2 - y[i])^2 + ($3 - z[i])^2); if (d > m) m = d }
	     END { if (i != n || n == 0) print "nan"; else printf "%.3e\n", m }' "$1" "$2"
}
# largest relative distance of the keys of a parameter file from the defaults
maxrel() {
	awk -v keys="$2" 'BEGIN { n = split(keys, k, ",") }
	    FNR == 1 { f++ } /^#/ { next }
	    f == 1 { d[$1] = $2 } f == 2 { p[$1] = $2 }
	    END { for (i = 1; i <= n; i++) { if (!(k[i] in p)) { print "nan"; exit }
	          r = (p[k[i]] - d[k[i]]) / d[k[i]]; if (r < 0) r = -r; if (r > m) m = r }
	          printf "%.3e\n", m }' data/params/default.txt "$1"
}

A="-P alpha_ant=2.1 -P beta_post=1.2 -P a_post=0.8 -P b_hoops=0.6 -P alpha_post=1.2"
VA=alpha_ant,beta_post,a_post,b_hoops,alpha_post

# the Taylor test: |Phi(s + eps psi) - Phi(s) - eps grad . psi| falls as eps^2
"$B/mv-fit" $A --vary $VA --target $T/eq.mv --check-gradient <$T/eq.mv >$T/taylor 2>$T/err
check "fit: --check-gradient prints 8 lines" [ "$(wc -l <$T/taylor)" -eq 8 ]
check "fit: the Taylor error falls as eps^2 (target)" \
	awk 'NR >= 2 && NR <= 5 { e[NR] = $2 } END { for (i = 2; i < 5; i++) { r = e[i] / e[i + 1]; if (r < 70 || r > 130) exit 1 } }' $T/taylor
"$B/mv-fit" --vary anterior,chordae --coapt both --tension ant_circ=0:1.4e4 --check-gradient \
	<$T/eq.mv >$T/taylor2 2>$T/err
check "fit: the Taylor error falls as eps^2 (coaptation, tension)" \
	awk 'NR >= 3 && NR <= 5 { e[NR] = $2 } END { for (i = 3; i < 5; i++) { r = e[i] / e[i + 1]; if (r < 70 || r > 130) exit 1 } }' $T/taylor2
"$B/mv-fit" $A --vary $VA --target $T/eq.mv --compare-fd 1e-6 <$T/eq.mv >$T/fd 2>$T/err
check "fit: adjoint and central differences agree to 1e-6" \
	awk '!/^#/ { n++; if (!($4 < 1e-6)) exit 1 } END { exit n != 5 }' $T/fd
check "fit: the adjoint gradient needs no factorization of its own" \
	grep -q '^# adjoint: .* the adjoint solve .* (0 factorizations' $T/fd

# recovery from three perturbations (5, 6 and 7 coefficients, 10-30 %)
recover() {
	_name=$1 _vary=$2; shift 2
	"$B/mv-fit" "$@" --vary $_vary --target $T/eq.mv --params-out $T/$_name.txt \
		<$T/eq.mv >$T/$_name.mv 2>$T/$_name.err
	_rel=$(maxrel $T/$_name.txt $_vary) _geo=$(maxdist $T/$_name.mv $T/eq.mv)
	check "fit: recovery $_name: coefficients to 1e-6 ($_rel)" num_close "$_rel" 0 1e-6
	check "fit: recovery $_name: geometry to 1e-8 cm ($_geo)" num_close "$_geo" 0 1e-8
}
recover A $VA $A
recover B alpha_hoops,mult_ant,a_ant,tree_scale,alpha_post,beta_post -P alpha_hoops=0.4 \
	-P mult_ant=1.8 -P a_ant=2.0 -P tree_scale=0.75 -P alpha_post=0.8 -P beta_post=1.1
recover C alpha_ant,b_ant,beta_ant,a_hoops,mult_post,mult_comm,root_ratio -P alpha_ant=1.5 \
	-P b_ant=1.8 -P beta_ant=1.25 -P a_hoops=2.4 -P mult_post=1.3 -P mult_comm=2.3 -P root_ratio=0.5
check "fit: the progress names the coefficients that moved" grep -q 'eval .* a_post +' $T/A.err
check "fit: the report counts the adjoint back-substitutions" grep -q 'adjoint back-substitutions' $T/A.err
check "fit: mv-mesh --params-out | mv-equilibrium is the fitted valve" \
	grep -q 'mv-equilibrium (the recipe, from the mesh.s guess): the same valve' $T/A.err
check "fit: well-conditioned fits are not called unidentifiable" sh -c "! grep -q 'not identifiable' $T/A.err"
"$B/mv-ring" -N 32 | "$B/mv-mesh" --params $T/A.txt >$T/remade.mv 2>$T/err
check "fit: mv-mesh reads --params-out and makes the fitted links" \
	awk 'FNR == 1 { f++; l = 0 } /^links/ { l = 1; next }
	     l && f == 1 { t[++n] = $5 } l && f == 2 { i++; r = ($5 - t[i]) / t[i]; if (r < 0) r = -r; if (r > m) m = r }
	     END { exit !(n > 0 && i == n && m < 1e-12) }' $T/A.mv $T/remade.mv

# tau_pressure and tau_length enter only as their ratio: not told apart
"$B/mv-fit" -P tau_pressure=110 --vary tau_pressure,tau_length --target $T/eq.mv \
	<$T/eq.mv >$T/tau.mv 2>$T/tau.err
check "fit: the Hessian names tau_pressure and tau_length as not identifiable" \
	grep -q 'not identifiable.*tau_pressure.*tau_length' $T/tau.err
check "fit: the degenerate pair still reaches the target" num_close "$(maxdist $T/tau.mv $T/eq.mv)" 0 1e-8

# a design goal the default misses: every anterior free-edge point within
# the ring's spacing of the posterior leaflet
"$B/mv-fit" --vary anterior,chordae --coapt anterior --range 2 <$T/eq.mv >$T/coapt.mv 2>$T/coapt.err
check "fit: the default's anterior free edge misses the posterior leaflet" \
	grep -Eq '^mv-fit: start: .* anterior [0-9]+ of 16 .*' $T/coapt.err
check "fit: the coaptation goal is met" grep -Eq '^mv-fit: fitted: .* anterior 16 of 16 ' $T/coapt.err
check "fit: the fitted valve is a stream with the solve's metadata" grep -q '^residual ' $T/coapt.mv

# bad input
cp $T/eq.mv $T/in
expect_fail "fit: unknown coefficient" 1 'mv-fit: --vary: unknown coefficient .alpha_nope.' \
	"$B/mv-fit" --vary alpha_nope --target $T/eq.mv
expect_fail "fit: a papillary root is no coefficient" 1 'root1 is a papillary root' \
	"$B/mv-fit" --vary root1 --target $T/eq.mv
expect_fail "fit: bounds that exclude the start" 1 'alpha_ant: the bounds \[2, 3\] exclude the start 1.75' \
	"$B/mv-fit" --vary alpha_ant --bound alpha_ant=2:3 --target $T/eq.mv
expect_fail "fit: bounds of a coefficient not varied" 1 'beta_ant is not a varied coefficient' \
	"$B/mv-fit" --vary alpha_ant --bound beta_ant=1:2 --target $T/eq.mv
"$B/mv-ring" -N 64 | "$B/mv-mesh" >$T/mesh64.mv
expect_fail "fit: a target of another N" 1 '--target: metadata N = 64, the stream.s N = 32' \
	"$B/mv-fit" --vary alpha_ant --target $T/mesh64.mv
expect_fail "fit: a goal not measurable on the stream" 1 '--tension nope: not measurable on this stream' \
	"$B/mv-fit" --vary alpha_ant --tension nope=0:1
expect_fail "fit: no goal" 1 'no goal' "$B/mv-fit" --vary alpha_ant
expect_fail "fit: no --vary" 1 '--vary: no coefficient' "$B/mv-fit" --target $T/eq.mv
expect_fail "fit: a bad --tension" 2 '--tension ant_circ=5: expected REGION=LO:HI' \
	"$B/mv-fit" --vary alpha_ant --tension ant_circ=5
expect_fail "fit: a bad --coapt" 2 '--coapt sideways: expected anterior, posterior or both' \
	"$B/mv-fit" --vary alpha_ant --coapt sideways
"$B/mv-ring" -N 32 | "$B/mv-mesh" -P alpha_ant=2 >$T/in
expect_fail "fit: the start coefficients are checked against the stream's links" 1 'not those of mv-mesh' \
	sh -c "awk '/^links/ { l = 1; print; next } l && !d { t = \$1; \$1 = \$2; \$2 = t; d = 1 } { print }' | \"$B/mv-fit\" --vary alpha_ant --target $T/eq.mv"
rm -f $T/in
