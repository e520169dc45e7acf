# Every EXAMPLES command of every manual page runs and exits 0: each
# literal block (and .Dl line) of the section, as the page prints it, in
# one directory per page, every command of it checked (bash -e -o
# pipefail).  Sizes are made small by the substitutions of shrink below
# (fewer columns, steps and a coarser grid); files the examples assume
# (loaded.mv, unloaded.mv, ...) are made first.  gnuplot is checked too:
# a warning (a missing column, an undefined value) fails the block, and
# no output line may end in a blank (an awk that prints an empty column).
. tests/cli/lib.sh
bin=$(cd "$MVBIN" && pwd)
mkdir -p $T/bin $T/fix
if command -v gnuplot >/dev/null 2>&1; then
	real=$(command -v gnuplot)
	cat >$T/bin/gnuplot <<EOF
#!/bin/sh
"$real" "\$@" 2>"$T/gnuplot.err"; rc=\$?
cat "$T/gnuplot.err" >&2
if grep -qi 'warning\|error\|undefined\|no valid' "$T/gnuplot.err"; then exit 1; fi
exit \$rc
EOF
	chmod +x $T/bin/gnuplot
fi
PATH=$T/bin:$bin:$PATH
export PATH

# the files the examples take as given, at N = 32
(
	cd $T/fix || exit 1
	mv-ring -N 32 | mv-mesh | mv-equilibrium -q >loaded.mv &&
	mv-constitute -q <loaded.mv >unloaded.mv &&
	mv-remesh -q --dx 0.375 <unloaded.mv >remeshed.mv &&
	mv-thicken -q --partition <remeshed.mv >valve.mv &&
	mv-pressure --scenario normal --dt 1e-3 --beats 3 |
		awk '!/^#/ { print $1, $4, ($4 > 0 ? 20 * $4 : -5) }' >table.txt &&
	{ echo '# t dp Q'; cat table.txt; } >flow.txt &&
	cp flow.txt beats.txt
) || nok "examples: the fixtures could not be made"

# shrink PAGE: the substitutions that make PAGE's examples small
shrink() {
	case $1 in
	mv-ibsim.1)
		echo 's/-N 128/-N 64/; s/--dx 0.1875/--dx 0.375/'
		echo 's/--scene chamber/--scene chamber --set n=16,16,32/'
		echo 's/t_end=0.01 /t_end=0.0004 /; s/t_end=2.4/t_end=0.0006/; s/t_end=3.2/t_end=0.0008/'
		echo 's/structure_every=125/structure_every=10/; s/--checkpoint-every 2000/--checkpoint-every 20/'
		# a short run has no complete beat: mv-flux reads three synthetic ones
		echo 's/mv-flux --skip-first < flow.txt/mv-flux --skip-first < beats.txt/'
		echo 's/--scene taylor-green/--scene taylor-green --steps 20/'
		echo 's/--set n=32,32,4/--set n=32,32,4 --steps 20/; s/--steps 1000/--steps 20/'
		echo 's/--scene membrane2d/--scene membrane2d --steps 20/; s/structure_every=500/structure_every=10/'
		echo 's/--checkpoint-every 100/--checkpoint-every 10 --steps 20/; s/--restart ibsim.ckpt/--restart ibsim.ckpt --steps 10/'
		;;
	mv-ibamr.1)
		echo 's/-N 128/-N 32/; s/-N 512/-N 32/; s/--dx 0.046875/--dx 0.1875/; s/n=128,128,256/n=32,32,64/' ;;
	mv-tune.1)
		# the server runs until stopped: one SIGINT (its status then 0; timeout
		# --foreground, or it signals the whole group and a second SIGINT kills)
		echo 's/^mv-tune --open$/timeout --foreground --preserve-status -s INT 3 mv-tune -N 32 --open/' ;;
	mv-equilibrium.1 | mv-constitute.1)
		echo 's/-N 256/-N 32/; s/-N 512/-N 64/; s/-N 128/-N 32/' ;;
	*)
		echo 's/-N 512/-N 64/; s/-N 256/-N 32/; s/-N 128/-N 32/' ;;
	esac
}

for page in man/*.[157]; do
	p=${page#man/}
	awk '/^\.Sh EXAMPLES/ { f = 1; next } /^\.Sh / { f = 0 }
	     f && /^\.Bd -literal/ { b = 1; n++; next }
	     f && b && /^\.Ed/ { b = 0; next }
	     f && b { print n "\t" $0; next }
	     f && /^\.Dl / { n++; sub(/^\.Dl /, ""); print n "\t" $0 }' "$page" |
		sed 's/\\e/\\/g; s/\\-/-/g; s/\\(mi/-/g' >$T/blocks
	[ -s $T/blocks ] || continue
	d=$T/run/$p
	mkdir -p "$d"
	cp $T/fix/* "$d"/
	shrink "$p" >$T/shrink.sed
	for n in $(cut -f1 $T/blocks | sort -un); do
		awk -F '\t' -v n="$n" '$1 == n { sub(/^[^\t]*\t/, ""); print }' $T/blocks >$T/block
		if [ "$p" = mv-scene.5 ] && grep -q '^n ' $T/block; then
			# a scene file, not commands: it must read (its drive beside it)
			cp $T/block "$d/example.scene"
			mv-pressure --scenario normal --coefficients >"$d/drive.txt"
			(cd "$d" && mv-ibsim --scene ./example.scene --print-scene) >$T/out 2>$T/err
			if [ $? -eq 0 ]; then ok "$p example $n (a scene file) reads"
			else nok "$p example $n (a scene file) reads: $(tail -1 $T/err)"; fi
			continue
		fi
		sed -f $T/shrink.sed $T/block >"$d/example$n.sh"
		(cd "$d" && bash -e -o pipefail "example$n.sh") >$T/out 2>$T/err
		rc=$?
		if [ $rc -eq 0 ]; then ok "$p example $n exits 0"
		else nok "$p example $n exits 0 (exit $rc: $(tail -1 $T/err))"; fi
		check "$p example $n: no output line ends in a blank (an empty column)" \
			sh -c "! grep -q '[[:blank:]]\$' $T/out"
	done
done
