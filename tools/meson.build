texanim_exe = executable('texanim', 'texanim.c',
  dependencies: [texanim_dep, m_dep, thread_dep],
  install: true)

bench_exe = executable('texanim-bench', 'bench.c', 'perlin_ref.c',
  dependencies: [texanim_dep, m_dep])
benchmark('noise', bench_exe, timeout: 600)
