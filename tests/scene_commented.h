/*
 * scene_commented.h: a scene with every kind of comment, blank lines, flow
 * and block parameters, an effect given by name only and one with no
 * parameters: the in-place edit tests (tests/test_preview.c) and the
 * record of what libfyaml's emitter keeps of it (tests/fyaml_emit.c).
 */
#ifndef TA_TESTS_SCENE_COMMENTED_H
#define TA_TESTS_SCENE_COMMENTED_H

static const char commented[] = "# head comment\n"
                                "texanim: 1\n"
                                "# before frames\n"
                                "frames: 8   # trailing\n"
                                "size: [64, 32]\n"
                                "\n"
                                "base:\n"
                                "  # before the first term\n"
                                "  - fbm: {octaves: 3, gain: 0.5}  # after fbm\n"
                                "  - noise:\n"
                                "      scale: 2   # trailing scale\n"
                                "      # own line\n"
                                "      weight: 0.5\n"
                                "  - noise\n"
                                "  - noise:\n"
                                "color:\n"
                                "  palette: {colors: [[0, 0, 0], [1, 1, 1]]}  # grey\n"
                                "# the end\n";

#endif /* TA_TESTS_SCENE_COMMENTED_H */
