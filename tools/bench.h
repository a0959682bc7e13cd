/* bench.h: the benchmark, shared by texanim-bench and `texanim bench`. */
#ifndef TA_TOOLS_BENCH_H
#define TA_TOOLS_BENCH_H
int ta_bench_main(int argc, char **argv);
#endif
