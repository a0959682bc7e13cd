# default_library=both only at the top level: a subproject's own default
# would override the parent's choice (Meson gives it precedence).
project('texanim', 'c',
  version: run_command(find_program('tools/version.sh'), check: true).stdout().strip(),
  license: 'MIT',
  meson_version: '>= 1.0.0',
  default_options: [
    'c_std=c99',
    'cpp_std=c++17',
    'warning_level=2',
    'buildtype=release',
  ] + (meson.is_subproject() ? [] : ['default_library=both']))

# What is built beside the library: 'auto' is on at the top level and off
# as a subproject, where the parent wants texanim_dep alone (and neither
# C++ nor OpenImageIO, which only the tools need).
is_sub = meson.is_subproject()
want_tools = get_option('tools').disable_auto_if(is_sub).allowed()
want_tests = get_option('tests').disable_auto_if(is_sub or not want_tools)
if want_tests.enabled() and not want_tools
  error('-Dtests=enabled needs the tools (-Dtools=enabled): the tests run texanim')
endif
want_tests = want_tests.allowed()
want_bench = get_option('bench').disable_auto_if(is_sub or not want_tools)
if want_bench.enabled() and not want_tools
  error('-Dbench=enabled needs the tools (-Dtools=enabled)')
endif
want_bench = want_bench.allowed()
if want_tools
  add_languages('cpp', required: true, native: false)
endif

cc = meson.get_compiler('c')

# The version lives in include/texanim/version.h; check that Meson read it right.
ver_h = files('include/texanim/version.h')
ver_parts = meson.project_version().split('.')
foreach part : [['MAJOR', 0], ['MINOR', 1], ['PATCH', 2]]
  # (the version in the prefix keeps Meson's cache of this check from
  # answering for an older version.h)
  v = cc.get_define('TA_VERSION_' + part[0],
                    prefix: '/* @0@ */\n#include "include/texanim/version.h"'.format(meson.project_version()),
                    include_directories: include_directories('.'))
  if v != ver_parts[part[1]]
    error('version.h and project version disagree on ' + part[0])
  endif
endforeach

extra_warnings = cc.get_supported_arguments([
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wpointer-arith',
  '-Wcast-align', '-Wwrite-strings', '-Wundef', '-Wformat=2', '-Wvla',
  '-Wdouble-promotion', '-Wmissing-declarations', '-Wold-style-definition',
  '-Werror=implicit-function-declaration', '-Werror=return-type', '-Werror=switch',
  '-Wno-unused-parameter',
])
add_project_arguments(extra_warnings, language: 'c')
# POSIX 2008 for newlocale/uselocale (locale-independent number text).
add_project_arguments('-D_POSIX_C_SOURCE=200809L', language: 'c')

m_dep = cc.find_library('m', required: false)
fyaml_dep = dependency('libfyaml')
thread_dep = dependency('threads')

inc = include_directories('include')
lib_inc = include_directories('lib')

lib_sources = files(
  'lib/error.c',
  'lib/suggest.c',
  'lib/cpu.c',
  'lib/memo.c',
  'lib/fmt.c',
  'lib/noise.c',
  'lib/noise_api.c',
  'lib/spline.c',
  'lib/timefn.c',
  'lib/scene.c',
  'lib/ir.c',
  'lib/lower.c',
  'lib/eval.c',
  'lib/eval_plan.c',
  'lib/expand.c',
  'lib/bound.c',
  'lib/buf.c',
  'lib/emit.c',
  'lib/loader.c',
  'lib/presets.c',
  'lib/stats.c',
  'effects/registry.c',
  'effects/fbm.c',
  'effects/noise.c',
  'effects/turbulence.c',
  'effects/terrain.c',
  'effects/flame.c',
  'effects/marble.c',
  'effects/wood.c',
  'effects/scale.c',
  'effects/power.c',
  'effects/remap.c',
  'effects/linear.c',
  'effects/helix.c',
  'effects/spiral.c',
  'effects/cycloid.c',
  'effects/perturb.c',
  'effects/attractor.c',
  'effects/lens.c',
  'effects/palette.c',
  'effects/palettes.c',
  'effects/hermite.c',
  'backends/registry.c',
  'backends/ir.c',
  'backends/cfamily.c',
  'backends/rsl.c',
  'backends/rsl_view.c',
  'backends/cview.c',
  'backends/glsl.c',
  'backends/osl.c',
  'backends/pov.c',
  'backends/pov_func.c',
  'backends/pov_chain.c',
)

embed_exe = executable('embed', 'tools/embed.c', native: true)
preset_files = files(
  'effects/presets/absorption.yaml',
  'effects/presets/apple.yaml',
  'effects/presets/clouds.yaml',
  'effects/presets/flame.yaml',
  'effects/presets/lava.yaml',
  'effects/presets/lens.yaml',
  'effects/presets/planet.yaml',
  'effects/presets/ripples.yaml',
  'effects/presets/smoke.yaml',
  'effects/presets/whirlpool.yaml',
)
presets_c = custom_target('presets.c',
  output: 'presets_data.c',
  input: preset_files,
  command: [embed_exe, '@OUTPUT@', '@INPUT@'])

# The SIMD paths (lib/cpu.h): on x86-64 with GCC or Clang the vectorising
# kernels are also built for AVX2 and AVX-512 and chosen at run time.
simd_x86 = host_machine.cpu_family() == 'x86_64' and cc.get_id() in ['gcc', 'clang']
lib_c_args = ['-DTA_BUILDING_LIB']
if simd_x86
  lib_c_args += ['-DTA_HAVE_X86_PATHS']
endif

# The batched noise kernels (lib/noise_simd_path.c), once per x86 path; the
# portable path is the scalar reference (faster than 128-bit lanes). No
# contraction into FMA: the paths must give the reference's bits.
simd_libs = []
if simd_x86
  foreach p : [['avx2', ['-mavx2', '-mfma']],
               ['avx512', ['-mavx512f', '-mavx512dq', '-mavx512bw', '-mavx512vl']]]
    simd_libs += static_library('noise_' + p[0], 'lib/noise_simd_path.c',
      include_directories: [inc, lib_inc],
      c_args: lib_c_args + p[1] + cc.get_supported_arguments('-ffp-contract=off', '-Wno-psabi')
              + ['-DTA_SIMD_PATH=' + p[0]],
      gnu_symbol_visibility: 'hidden',
      pic: true)
  endforeach
endif
# The evaluator's op kernels and block loop (lib/eval_kern.c), once per
# path. -ffp-contract=off on every path: no multiply-add is fused that the
# reference rounds twice, so every path gives the reference's bits.
eval_kern_args = lib_c_args + ['-ffp-contract=off', '-fno-math-errno', '-fno-trapping-math']
eval_kern_paths = [['portable', ['-DTA_EVAL_PORTABLE']]]
if simd_x86
  eval_kern_paths += [['avx2', ['-mavx2', '-mfma']],
                      ['avx512', ['-mavx512f', '-mavx512dq', '-mavx512bw', '-mavx512vl',
                                  '-mprefer-vector-width=512']]]
endif
eval_kern_libs = []
foreach path : eval_kern_paths
  eval_kern_libs += static_library('eval_' + path[0], 'lib/eval_kern.c',
    include_directories: [inc, lib_inc],
    c_args: eval_kern_args + ['-DTA_EVAL_PATH=' + path[0]] + path[1],
    dependencies: [fyaml_dep],
    gnu_symbol_visibility: 'hidden',
    pic: true)
endforeach

libtexanim = library('texanim', lib_sources, presets_c,
  include_directories: [inc, lib_inc],
  c_args: lib_c_args,
  link_whole: simd_libs + eval_kern_libs,
  dependencies: [m_dep, fyaml_dep, thread_dep],
  gnu_symbol_visibility: 'hidden',
  version: meson.project_version(),
  # Before 1.0 every minor version may break the ABI: the soname carries it
  # (libtexanim.so.0.2); from 1.0 on, the major alone (Meson's default).
  soversion: ver_parts[0] == '0' ? '0.' + ver_parts[1] : ver_parts[0],
  install: true)

texanim_dep = declare_dependency(link_with: libtexanim, include_directories: inc,
  dependencies: get_option('default_library') == 'static' ? [m_dep, fyaml_dep, thread_dep] : [])
meson.override_dependency('texanim', texanim_dep)

# Internal objects for unit tests that reach below the public API: the
# static half of the library, or (default_library=shared) the shared
# library's objects and kernels in a static archive of their own.
if want_tests
  if get_option('default_library') == 'both'
    libtexanim_static = libtexanim.get_static_lib()
  elif get_option('default_library') == 'static'
    libtexanim_static = libtexanim
  else
    libtexanim_static = static_library('texanim_internal',
      objects: libtexanim.extract_all_objects(recursive: false),
      link_whole: simd_libs + eval_kern_libs)
  endif
  texanim_internal_dep = declare_dependency(link_with: libtexanim_static,
    include_directories: [inc, lib_inc, include_directories('backends')],
    dependencies: [m_dep, fyaml_dep, thread_dep])
endif

install_man('man/texanim.1', 'man/texanim.3', 'man/texanim.5')
install_subdir('include/texanim', install_dir: get_option('includedir'))

pkg = import('pkgconfig')
pkg.generate(libtexanim,
  name: 'texanim',
  description: 'Animated procedural textures emitted as RenderMan SL and POV-Ray SDL',
  libraries_private: ['-lm'],
  requires_private: ['libfyaml'])

if want_tools
  subdir('tools')
endif
if want_tests
  subdir('tests')
endif

summary({
  'build type': get_option('buildtype'),
  'library': get_option('default_library'),
  'tools': want_tools,
  'tests': want_tests,
  'bench': want_bench,
  'cmocka': want_tests ? cmocka_dep.found() : false,
  'preview (libmicrohttpd)': want_tools ? mhd_dep.found() : false,
}, section: 'texanim')

if want_tests
  # 'valgrind' finds the errors; 'origins', valgrind with --track-origins
  # (1.5x the time), also says where an uninitialised value came from, for
  # a failure's rerun.
  valgrind_args = [find_program('valgrind', required: false).found() ? 'valgrind' : 'false',
                   '--error-exitcode=1', '--leak-check=full', '--errors-for-leak-kinds=definite,indirect',
                   '-q']
  add_test_setup('valgrind', exe_wrapper: valgrind_args, env: ['TA_TEST_LIGHT=1'],
    timeout_multiplier: 20)
  add_test_setup('origins', exe_wrapper: valgrind_args + ['--track-origins=yes'],
    env: ['TA_TEST_LIGHT=1'], timeout_multiplier: 20)
endif
