cmocka_dep = dependency('cmocka', required: true)

# One cmocka executable per area; all in suite 'unit'.
unit_tests = {
  'noise': 'test_noise.c',
  'spline': 'test_spline.c',
  'timefn': 'test_timefn.c',
  'ir': 'test_ir.c',
  'api': 'test_api.c',
  'colors': 'test_colors.c',
  'bases': 'test_bases.c',
  'motions': 'test_motions.c',
  'loader': 'test_loader.c',
  'presets': 'test_presets.c',
  'rsl': 'test_rsl.c',
  'locale': 'test_locale.c',
  'limits': 'test_limits.c',
  'fullrun': 'test_fullrun.c',
  'detail': 'test_detail.c',
  'expand': 'test_expand.c',
  'noise_api': 'test_noise_api.c',
  'noise_simd': 'test_noise_simd.c',
  'eval_paths': 'test_eval_paths.c',
}
unit_exes = {}
foreach name, src : unit_tests
  exe = executable('test_' + name, src,
    dependencies: [texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
  test(name, exe, suite: 'unit', timeout: 300)
  unit_exes += {name: exe}
endforeach

# texanim preview's request handling and JSON writer, without sockets
# (tools/preview/server.c; built with or without libmicrohttpd), and the
# in-place edits of the scene text (tools/preview/yedit.c).
test_preview = executable('test_preview', 'test_preview.c', '../tools/cli_util.c',
  include_directories: preview_inc,
  link_with: preview_lib,
  dependencies: [texanim_dep, cmocka_dep, m_dep, thread_dep, fyaml_dep])
test('preview', test_preview, suite: 'unit', timeout: 300)

# The tool's file helpers (tools/cli_util.c): each way of the no-replace
# rename, forced in turn.
test_cli = executable('test_cli', 'test_cli.c', '../tools/cli_util.c',
  include_directories: preview_inc,
  dependencies: [texanim_dep, cmocka_dep, m_dep, thread_dep])
test('cli rename', test_cli, suite: 'unit', timeout: 60)
# What libfyaml's emitter keeps of comments and layout (printed): why the
# preview edits the text in place (tools/preview/yedit.h).
test('libfyaml emitter', executable('fyaml_emit', 'fyaml_emit.c', dependencies: [fyaml_dep]),
  suite: 'docs')

# The POV-Ray emitter: 'pov emit' checks the emitted text (structure, INI,
# errors) and needs no POV-Ray; 'pov' evaluates the emitted functions in
# POV-Ray against ta_eval and renders (exit 77, skipped, without povray).
test_pov = executable('test_pov', 'test_pov.c',
  dependencies: [texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
test('pov emit', test_pov, args: ['emit'], suite: 'unit', timeout: 300)
test('pov', test_pov, args: ['povray'], suite: 'render', timeout: 600)
# Option color-map: every preset at 128x128 x 2 frames within one 8-bit sRGB level of
# the C reference (exit 77 without povray).
test('pov color-map', test_pov, args: ['colormap'], suite: 'render', timeout: 600)
# POV-Ray renders the reference renderer's images: every preset and the camera scenes of
# tests/data; exact mode to one 16-bit step, native mode measured (tests/render.sh).
test('render images', find_program('render.sh'),
  args: [texanim_exe, meson.current_source_dir() / 'data'],
  suite: 'render',
  is_parallel: false,
  timeout: 900)

# The per-op GPU cases of tests/gl/test_glsl_ops.c in headless Chromium's
# WebGL2 on SwiftShader (tests/webgl.sh, tests/browser; no EGL needed here:
# skipped without the browser tool unless TA_REQUIRE has it).
webgl_ops = executable('webgl_ops', 'gl/webgl_ops.c',
  dependencies: [texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
test('webgl ops', find_program('webgl.sh'), args: [webgl_ops], suite: 'gpu', timeout: 600)

# texanim preview's page in headless Chromium (tests/preview.sh,
# tests/browser/preview.mjs): every preset loads with no console error and
# draws what texanim render draws (linear within 1/255, 8-bit within one
# step); the security checks through real HTTP. Skipped without the browser
# tool or without libmicrohttpd.
test('preview browser', find_program('preview.sh'),
  args: [texanim_exe, meson.current_build_dir() / 'preview.png'],
  suite: 'browser',
  is_parallel: false,
  timeout: 900)

# The page's milliseconds per frame at 256x256 and 512x512 (SwiftShader)
# next to texanim render's on the same machine (tests/bench-preview.sh).
benchmark('preview', find_program('bench-preview.sh'),
  args: [texanim_exe, meson.project_source_root() / 'effects' / 'presets'],
  timeout: 900)

# A missing tool is a skip (exit 77), and a failure when TA_REQUIRE names it
# (tests/require.sh, tests/test_common.h): tests that need povray, iinfo,
# groff or de_DE.UTF-8 run with them hidden (tests/missing-tools.sh).
test('missing tools', find_program('missing-tools.sh'),
  args: [meson.project_build_root(), meson.project_source_root()],
  depends: [test_pov, unit_exes['locale'], texanim_exe, webgl_ops],
  suite: 'render',
  timeout: 300)

# Aqsis renders the emitted RIB and view shader of every preset, the camera scenes of
# tests/data and two eye-inside-sphere scenes as the reference renderer draws them: exact
# mode within the thresholds of tests/aqsis.sh, native mode measured. Skipped (77) when aqsl
# or aqsis is not on PATH, unless TA_REQUIRE contains aqsis.
test('aqsis', find_program('aqsis.sh'),
  args: [texanim_exe, meson.current_source_dir() / 'data'],
  suite: 'aqsis',
  is_parallel: false,
  timeout: 900)

# Every GLSL output of every preset and camera scene, both versions, compiled by
# glslangValidator (tests/glsl.sh; skipped without it unless TA_REQUIRE has glslang).
test('glsl', find_program('glsl.sh'),
  args: [texanim_exe, meson.current_source_dir() / 'data'],
  suite: 'glsl',
  timeout: 300)

# OSL compiles every preset's shaders with oslc (no warning) and testshade runs
# the shader at the reference renderer's pixel centres against the C reference
# (tests/osl.sh; skipped without oslc and testshade unless TA_REQUIRE has osl).
osl_ref = executable('osl_ref', 'osl_ref.c', dependencies: [texanim_dep, m_dep])
test('osl', find_program('osl.sh'),
  args: [texanim_exe, osl_ref],
  suite: 'osl',
  is_parallel: false,
  timeout: 900)

# Stability where methods fail: large coordinates, degenerate motions,
# overshoot, time outside [0,1], non-finite input, a sweep of random scenes.
test_stability = executable('test_stability', 'test_stability.c',
  dependencies: [texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
test('stability', test_stability, suite: 'stability', timeout: 300)

# Every public header compiles on its own under -std=c99 -Wpedantic.
headers = ['version.h', 'common.h', 'noise.h', 'spline.h', 'timefn.h', 'scene.h', 'prog.h',
           'emit.h', 'loader.h', 'presets.h', 'texanim.h']
foreach h : headers
  src = configure_file(input: 'header_test.c.in',
    output: 'header_' + h.underscorify() + '.c',
    configuration: {'HEADER': h})
  exe = executable('header_' + h.underscorify(), src,
    include_directories: inc,
    c_args: ['-std=c99', '-Wpedantic', '-Werror', '-Wall', '-Wextra'])
  test('header ' + h, exe, suite: 'headers')
endforeach

# The README's first command's main job, run in a temporary directory.
test('mainjob', find_program('mainjob.sh'),
  args: [texanim_exe],
  suite: 'mainjob',
  timeout: 300)

# Golden files: the emitted RSL, POV-Ray and IR code of every preset (tests/golden/).
# Regenerate with TA_UPDATE_GOLDEN=1 meson test -C build golden (see tests/golden.sh).
test('golden', find_program('golden.sh'),
  args: [texanim_exe, meson.current_source_dir() / 'golden'],
  suite: 'golden',
  timeout: 300)

# The command-line tool end to end: exit statuses, messages, outputs, no leftovers.
test('cli', find_program('cli.sh'),
  args: [meson.project_build_root(), meson.project_source_root()],
  depends: [texanim_exe],
  suite: 'cli',
  timeout: 600)

# The tool's output files and processes: no file replaced at the rename
# (concurrent runs), outputs of one run that are one file, stdout write
# errors, pattern widths, emit's directories, signals during pov.
test('outputs', find_program('outputs.sh'), args: [meson.project_build_root()],
  depends: [texanim_exe],
  suite: 'cli',
  timeout: 600)

# The benchmark binary runs (figures are not asserted: that is the benchmark's job).
# Its own suite: it links OpenImageIO (the RSL study reads Aqsis's TIFFs), whose
# start-up code valgrind cannot run (SIGILL in libhwy), so .ci/run gives it to
# the sanitizer build but not to the valgrind run of the unit suite.
if want_bench
  test('bench smoke', bench_exe, args: ['--quick', '--no-pov', '--no-glsl'], suite: 'bench',
    timeout: 120)
  # The GLSL study opens the GL driver: suite gpu, outside the sanitizer runs.
  test('bench glsl smoke', bench_exe, args: ['--quick', '--only', 'glsl'], suite: 'gpu',
    timeout: 120)
endif

# The effect reference in texanim(5) is the descriptors' (see tools/update-man.sh).
test('man effects', find_program('../tools/update-man.sh'),
  args: [gen_man_effects, meson.project_source_root() / 'man' / 'texanim.5'],
  suite: 'docs')
test('man lint', find_program('man-lint.sh'),
  args: [meson.project_source_root() / 'man'],
  suite: 'docs')
# Every TA_API function and every member of every public struct has an
# entry in texanim(3) (the entry format is at the top of man-complete.sh).
test('man complete', find_program('man-complete.sh'),
  args: [meson.project_source_root() / 'man' / 'texanim.3',
         meson.project_source_root() / 'include'],
  suite: 'docs')
test('man example', find_program('man-example.sh'),
  args: [meson.project_source_root() / 'man' / 'texanim.3',
         meson.project_source_root() / 'include', meson.project_build_root()],
  depends: [libtexanim],
  suite: 'docs')

# Fuzzing: the whole path (bytes -> loader -> lowering -> evaluation -> every
# emitter). The replay runs the corpus with any compiler (and under the
# sanitizers in CI); with clang, fuzz_scene is a libFuzzer target.
fuzz_replay = executable('fuzz_replay', 'fuzz/fuzz_scene.c', 'fuzz/replay.c',
  dependencies: [texanim_internal_dep, m_dep])
test('fuzz corpus', fuzz_replay, args: [meson.current_source_dir() / 'fuzz' / 'corpus'],
  env: ['ASAN_OPTIONS=detect_leaks=1:abort_on_error=1',
        'UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1'],
  suite: 'fuzz', timeout: 300)
# clang with libFuzzer builds the fuzz_* targets (here and below)
have_libfuzzer = cc.get_id() == 'clang' and cc.links('''#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }''',
    args: ['-fsanitize=fuzzer'], name: 'libFuzzer')
if have_libfuzzer
  # the library's sources with the fuzzer's coverage; its per-path SIMD
  # kernels linked as they are built for the library
  executable('fuzz_scene', 'fuzz/fuzz_scene.c', lib_sources, presets_c,
    c_args: lib_c_args + ['-fsanitize=fuzzer'], link_args: ['-fsanitize=fuzzer'],
    link_whole: simd_libs + eval_kern_libs,
    include_directories: [inc, lib_inc], dependencies: [m_dep, fyaml_dep])
endif

# The emitter registry with hostile requests (tests/fuzz/fuzz_emit.c): every
# backend, part, mode and option, bad prefixes, base names, sizes and exposed
# names; a replay over its corpus in suite 'fuzz', a libFuzzer target with
# clang (built like fuzz_scene).
fuzz_emit_replay = executable('fuzz_emit_replay', 'fuzz/fuzz_emit.c', 'fuzz/replay.c',
  dependencies: [texanim_internal_dep, m_dep])
test('fuzz emit corpus', fuzz_emit_replay,
  args: [meson.current_source_dir() / 'fuzz' / 'corpus-emit'],
  env: ['ASAN_OPTIONS=detect_leaks=1:abort_on_error=1',
        'UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1'],
  suite: 'fuzz', timeout: 300)
if have_libfuzzer
  executable('fuzz_emit', 'fuzz/fuzz_emit.c', lib_sources, presets_c,
    c_args: lib_c_args + ['-fsanitize=fuzzer'], link_args: ['-fsanitize=fuzzer'],
    link_whole: simd_libs + eval_kern_libs,
    include_directories: [inc, lib_inc], dependencies: [m_dep, fyaml_dep])
endif

# texanim preview's request handler without sockets (tests/fuzz/fuzz_preview.c):
# requests from the input against a server on a private folder, a stand-in
# for the render process; built like fuzz_scene.
fuzz_preview_replay = executable('fuzz_preview_replay', 'fuzz/fuzz_preview.c', 'fuzz/replay.c',
  '../tools/cli_util.c',
  include_directories: preview_inc,
  link_with: preview_lib,
  dependencies: [texanim_dep, m_dep, thread_dep, fyaml_dep])
test('fuzz preview corpus', fuzz_preview_replay,
  args: [meson.current_source_dir() / 'fuzz' / 'corpus-preview'],
  env: ['ASAN_OPTIONS=detect_leaks=1:abort_on_error=1',
        'UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1'],
  suite: 'fuzz', timeout: 300)
if have_libfuzzer
  executable('fuzz_preview', 'fuzz/fuzz_preview.c', '../tools/preview/server.c',
    '../tools/preview/json.c', '../tools/preview/yedit.c', page_c, '../tools/cli_util.c',
    lib_sources, presets_c,
    c_args: lib_c_args + ['-fsanitize=fuzzer'], link_args: ['-fsanitize=fuzzer'],
    link_whole: simd_libs + eval_kern_libs,
    include_directories: [inc, lib_inc, preview_inc],
    dependencies: [m_dep, thread_dep, fyaml_dep])
endif

# The bad-input catalogue through the real tool: message, exit code, no file left.
# TA_SANITIZE: the out-of-memory cases (ulimit -v) skip under the sanitizers.
test('badinput', find_program('badinput.sh'), args: [meson.project_build_root()],
  env: ['TA_SANITIZE=' + get_option('b_sanitize')],
  depends: [texanim_exe], suite: 'badinput', timeout: 600)

# Generated-code safety, POV-Ray isolation and determinism through the tool.
test('safety', find_program('safety.sh'), args: [meson.project_build_root()],
  depends: [texanim_exe], suite: 'safety', timeout: 600)

# The reference algorithms exist once (lib/expand.c and the C kernels): no
# copy of the noise hash or the fade under backends/ or tools/.
test('no copies', find_program('no-copies.sh'), args: [meson.project_source_root()],
  suite: 'unit')

# The headless OpenGL ES 3 render harness (tests/gl/glrun.h): EGL's
# surfaceless platform, so Mesa's llvmpipe renders with no display. Built
# only where EGL and GLESv2 are found; test_glrun is skipped (77) without a
# driver, unless TA_REQUIRE contains gl. Under --setup valgrind it shows no
# errors, but fails on a leak inside Mesa's driver (llvmpipe's first draw).
egl_dep = dependency('egl', required: get_option('gl'))
gles_dep = dependency('glesv2', required: get_option('gl'))
if egl_dep.found() and gles_dep.found()
  glrun_lib = static_library('glrun', 'gl/glrun.c',
    dependencies: [egl_dep, gles_dep])
  glrun_dep = declare_dependency(link_with: glrun_lib,
    include_directories: include_directories('gl'),
    dependencies: [egl_dep, gles_dep])
  glrun_exe = executable('glrun', 'gl/glrun_main.c', dependencies: [glrun_dep])
  test_glrun = executable('test_glrun', 'gl/test_glrun.c',
    dependencies: [glrun_dep, cmocka_dep, m_dep])
  test('glrun', test_glrun, suite: 'gpu', timeout: 300)
  # The GLSL backend rendered on the GPU: every preset's snippet, fragment
  # shader and Shadertoy form against the C evaluators (tests/gl/test_glsl.c).
  test_glsl = executable('test_glsl', 'gl/test_glsl.c',
    dependencies: [glrun_dep, texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
  test('glsl gpu', test_glsl, suite: 'gpu', timeout: 600)
  # Every op through the GLSL backend on the GPU against the C float
  # evaluator of the expanded program (tests/gl/test_glsl_ops.c).
  test_glsl_ops = executable('test_glsl_ops', 'gl/test_glsl_ops.c',
    dependencies: [glrun_dep, texanim_internal_dep, cmocka_dep, m_dep, thread_dep])
  test('glsl ops', test_glsl_ops, suite: 'gpu', timeout: 600)
endif

# texanim as a Meson subproject of a temporary parent (tests/subproject.sh):
# default_library both, static, shared and -Dtexanim:default_library=static
# build and link texanim_dep, with no tool, test, benchmark or C++ of
# texanim configured; the top level configures with static and shared.
test('subproject', find_program('subproject.sh'),
  args: [meson.project_source_root()],
  suite: 'build',
  is_parallel: false,
  timeout: 300)

# Start-up (tests/startup.sh): the commands that touch no image load no
# OpenImageIO and no libmicrohttpd; render loads the image module and writes
# the stored reference frame byte for byte; a missing or wrong module is a
# clear error; the texanim of `meson install --destdir` finds its module.
test('startup', find_program('startup.sh'),
  args: [meson.project_build_root(), meson.project_source_root(),
         find_program('meson').full_path(), get_option('prefix'), get_option('bindir'),
         get_option('libdir')],
  depends: [texanim_exe, imgmod],
  suite: 'cli',
  timeout: 300)

# texanim farm slurm, render/pov --missing and texanim assemble without a
# cluster (tests/farm.sh: the job's scripts run by hand, a stand-in sbatch,
# hostile names), and on a real one-node Slurm brought up and torn down by
# the test (tests/slurm.sh: a failed task and a SIGKILLed one, resubmitted;
# skipped without the Slurm and MUNGE packages unless TA_REQUIRE has slurm).
test('farm', find_program('farm.sh'), args: [texanim_exe], suite: 'farm', timeout: 300)
test('slurm', find_program('slurm.sh'), args: [texanim_exe], suite: 'farm',
  is_parallel: false, timeout: 300)

# POV-Ray includes used in one's own scenes (tests/povinc.sh): two presets'
# includes with their default prefixes in one scene, one include twice,
# media densities, the transmit pigment over a checker, and
# docs/pov-two-times.pov (two spheres from one include at two times) equal
# to includes folded at those times. Skipped without povray.
test('povinc', find_program('povinc.sh'),
  args: [texanim_exe],
  suite: 'render',
  timeout: 600)

# The default prefix and file names of `texanim emit` from the scene's or
# preset's name, long names cut and hashed (tests/emit-names.sh).
test('emit names', find_program('emit-names.sh'),
  args: [texanim_exe],
  suite: 'cli',
  timeout: 300)
