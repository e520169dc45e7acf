# bench io: write and read streams of n vertices and n links.
out=bench/results/io.txt
{
	echo "# mv stream I/O: write to /dev/null, read a file from the page cache:"
	echo "# n vertices (x y z region), alone and with"
	echo "# n links (a b region law tmax lscale); threads = OMP_NUM_THREADS"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=io ($MVBENCHBIN/io N)"
	echo "# what                 threads  n        write[s]  read[s]  size[MB]"
	for what in vertices vertices+links; do
		for th in 1 2; do
			for n in 100000 1000000; do
				OMP_NUM_THREADS=$th "$MVBENCHBIN/io" $n "${TMPDIR:-/tmp}/mv-bench-io.$$" $([ $what = vertices ] && echo vertices) |
					awk -v w="$what" -v th=$th '{ printf "%-22s %7s  %-8s %8s %8s %9s\n", w, th, $1, $2, $3, $4 }'
			done
		done
	done
} >"$out"
cat "$out"
{
	echo
	echo "# number conversion, ns per number over 10^6 doubles (one run):"
	echo "# printf(%.17g)  mv_num_format  strtod  mv_num_parse  format-speedup  parse-speedup"
	"$MVBENCHBIN/num" | awk '{ printf "%15s %14s %7s %13s %15sx %13sx\n", $1, $2, $3, $4, $5, $6 }'
} >>"$out"
tail -3 "$out"
