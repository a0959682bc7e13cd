oiio_dep = dependency('OpenImageIO')
taimage = static_library('taimage', 'image.cc', dependencies: [oiio_dep])
taimage_dep = declare_dependency(link_with: taimage, include_directories: include_directories('.'),
  dependencies: [oiio_dep])

# The benchmark (tools/bench/: one file per study), in texanim-bench and in
# `texanim bench`.
bench_sources = files(
  'bench/main.c',
  'bench/report.c',
  'bench/scene.c',
  'bench/util.c',
  'bench/noise.c',
  'bench/precision.c',
  'bench/main_study.c',
  'bench/octaves.c',
  'bench/pov.c',
  'bench/rsl.c',
  'bench/glsl.c',
  'bench/perlin_ref.c',
)

# texanim preview (tools/cmd_preview.c): the request handling
# (tools/preview/server.c, no HTTP; unit-tested in tests/test_preview.c) and
# the page's files embedded as the presets are; the HTTP layer needs
# libmicrohttpd (the Meson feature 'preview').
mhd_dep = dependency('libmicrohttpd', required: get_option('preview'))
dl_dep = dependency('dl')
# The executable opens libmicrohttpd when the preview starts its server
# (tools/mhd_lazy.h): its headers are used, its library is not linked. The
# file name to open is the one a program linked with it loads, found by
# running one (its soname; libmicrohttpd.so.12 when cross-compiling).
mhd_lib_name = 'libmicrohttpd.so.12'
mhd_compile_dep = mhd_dep
if mhd_dep.found()
  mhd_compile_dep = mhd_dep.partial_dependency(compile_args: true, includes: true)
  if meson.can_run_host_binaries()
    mhd_probe = cc.run('''#define _GNU_SOURCE
#include <link.h>
#include <stdio.h>
#include <string.h>
#include <microhttpd.h>
static int found(struct dl_phdr_info *info, size_t size, void *data)
{
    const char *s = strrchr(info->dlpi_name, '/');
    (void)size;
    (void)data;
    s = s ? s + 1 : info->dlpi_name;
    if (strncmp(s, "libmicrohttpd.so", 16))
        return 0;
    puts(s);
    return 1;
}
int main(int argc, char **argv)
{
    (void)argv;
    if (argc > 99)
        MHD_stop_daemon(NULL);
    return dl_iterate_phdr(found, NULL) ? 0 : 1;
}''', dependencies: [mhd_dep], name: 'the file name of libmicrohttpd')
    if mhd_probe.compiled() and mhd_probe.returncode() == 0
      mhd_lib_name = mhd_probe.stdout().strip()
    endif
  endif
endif
page_files = files('preview/index.html', 'preview/app.js', 'preview/style.css')
page_c = custom_target('page_data.c',
  output: 'page_data.c',
  input: page_files,
  command: [embed_exe, '--page', '@OUTPUT@', '@INPUT@'])
preview_inc = include_directories('.', 'preview')
preview_lib = static_library('tapreview', 'preview/server.c', 'preview/json.c',
  'preview/yedit.c', page_c,
  include_directories: [preview_inc, include_directories('../lib')], # lib/fy_util.h
  dependencies: [texanim_dep, fyaml_dep])

# The image module (tools/imgmod.h): image.cc and OpenImageIO in
# texanim-image.so, which the texanim executable opens on its first image,
# so that the commands that read or write none load no OpenImageIO. It is
# installed in libdir/texanim and found there relative to the executable
# (bin/../lib/...) or at the prefix; in the build tree it lies next to
# tools/texanim.
imgmod_install_dir = get_option('libdir') / 'texanim'
imgmod_rel = ''
if not get_option('bindir').startswith('/') and not get_option('libdir').startswith('/')
  ups = []
  foreach part : get_option('bindir').split('/')
    ups += '..'
  endforeach
  imgmod_rel = '/'.join(ups) / imgmod_install_dir
endif
imgmod_map = meson.current_source_dir() / 'imgmod.map'
imgmod = shared_module('texanim-image', 'imgmod.c',
  name_prefix: '',
  include_directories: inc,
  link_whole: taimage,
  dependencies: [oiio_dep],
  link_args: ['-Wl,--version-script=' + imgmod_map],
  link_depends: files('imgmod.map'),
  install: true,
  install_dir: imgmod_install_dir)

texanim_exe = executable('texanim', 'texanim.c', 'cli_util.c', 'cmd_render.c', 'cmd_emit.c',
  'cmd_preview.c', 'povsandbox.c', 'frames.c', 'cmd_assemble.c', 'cmd_farm.c', 'imgmod_load.c',
  mhd_dep.found() ? 'mhd_lazy.c' : [],
  bench_sources,
  c_args: ['-DTA_BENCH_NO_MAIN', '-DTA_PREVIEW=@0@'.format(mhd_dep.found() ? 1 : 0),
           '-DMHD_LIB_NAME="@0@"'.format(mhd_lib_name),
           '-DTAI_MODULE_DIR="@0@"'.format(get_option('prefix') / imgmod_install_dir),
           '-DTAI_MODULE_REL="@0@"'.format(imgmod_rel)],
  include_directories: preview_inc,
  link_with: [preview_lib],
  # the module is built with the executable (the tests run the executable)
  link_depends: imgmod,
  dependencies: [texanim_dep, m_dep, thread_dep, mhd_compile_dep, dl_dep],
  install: true)

if want_bench
  # texanim-bench's GLSL study draws through the tests' headless GL harness
  # (tests/gl/glrun.c) where EGL and GLESv2 are found; the CLI links no GL.
  bench_gl_args = []
  bench_gl_deps = []
  bench_egl_dep = dependency('egl', required: get_option('gl'))
  bench_gles_dep = dependency('glesv2', required: get_option('gl'))
  bench_gl_sources = []
  if bench_egl_dep.found() and bench_gles_dep.found()
    bench_gl_args = ['-DTA_BENCH_GL']
    bench_gl_deps = [bench_egl_dep, bench_gles_dep]
    bench_gl_sources = files('../tests/gl/glrun.c')
  endif
  bench_exe = executable('texanim-bench', bench_sources, 'cli_util.c', 'povsandbox.c', bench_gl_sources,
    c_args: ['-DTA_BENCH_CHART_GP="@0@"'.format(meson.current_source_dir() / 'bench-chart.gp')]
      + bench_gl_args,
    include_directories: include_directories('../tests/gl'),
    dependencies: [texanim_dep, taimage_dep, m_dep, thread_dep] + bench_gl_deps)
  benchmark('speed and accuracy', bench_exe,
    args: ['--chart', meson.current_build_dir() / 'bench'], timeout: 900)
  # Its GLSL study alone: the fragment shader on llvmpipe against the C reference.
  benchmark('glsl llvmpipe', bench_exe, args: ['--only', 'glsl'], timeout: 600)
  # The driver of tools/bench-against.sh (which compiles it against each build
  # itself); built here so that it stays warning-clean with the project's flags.
  evalcmp_exe = executable('texanim-evalcmp', 'bench/evalcmp.c', dependencies: [texanim_dep])
  # The script's plumbing: this build against itself, one round at 16x16, the
  # same frames for every preset (times are not looked at).
  if want_tests
    test('bench-against smoke', find_program('bench/against_smoke.sh'),
      args: [files('bench-against.sh'), meson.project_build_root()],
      depends: [evalcmp_exe, libtexanim], suite: 'bench', timeout: 120)
  endif
endif

gen_man_effects = executable('gen-man-effects', 'gen-man-effects.c',
  dependencies: [texanim_dep])
run_target('update-man', command: [find_program('update-man.sh'), gen_man_effects,
  meson.project_source_root() / 'man' / 'texanim.5', '--update'])

# texanim-startup (tools/bench/startup.c): the CLI's start-up time and
# resident size for the commands that touch no image, against a 16x16
# render in the same run (issue 18).
if want_bench
  startup_exe = executable('texanim-startup', 'bench/startup.c')
  benchmark('startup', startup_exe, args: [texanim_exe], timeout: 600)
  if want_tests
    # one round: every command runs and exits 0 (times are not looked at)
    test('startup bench smoke', startup_exe, args: [texanim_exe, '--runs', '1'],
      depends: [imgmod], suite: 'bench', timeout: 120)
  endif
endif
