/* bench.h: the benchmark's entry point, shared by texanim-bench and
 * `texanim bench` (the benchmark itself: tools/bench/). */
#ifndef TA_TOOLS_BENCH_H
#define TA_TOOLS_BENCH_H
int ta_bench_main(int argc, char **argv);
#endif
