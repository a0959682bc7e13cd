#version 300 es
/* texanim fragment shader ta (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 ta_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v11)
{
    highp float ta_imod12 = ta_v11 - 289.0 * floor((ta_v11 + 0.5) / 289.0);
    highp float ta_mul13 = (34.0 * ta_imod12 + 10.0) * ta_imod12;
    return ta_mul13 - 289.0 * floor((ta_mul13 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t15)
{
    return ta_t15 * ta_t15 * ta_t15 * (ta_t15 * (ta_t15 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t17, highp float ta_a18, highp float ta_b19)
{
    return ta_a18 + ta_t17 * (ta_b19 - ta_a18);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v21, highp float ta_sm22)
{
    highp float ta_add23 = floor(ta_v21) + ta_sm22;
    highp float ta_sub24 = ta_add23 - 289.0 * floor(ta_add23 * 0.0034602076124567475);
    highp float ta_sellt25 = ta_sub24 < 0.0 ? ta_sub24 + 289.0 : ta_sub24;
    return ta_sellt25 < 288.5 ? ta_sellt25 : ta_sellt25 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h27, highp float ta_x28, highp float ta_y29, highp float ta_z30)
{
    highp float ta_imod31 = ta_h27 - 16.0 * floor((ta_h27 + 0.5) / 16.0);
    highp float ta_imod32 = ta_imod31 - 2.0 * floor((ta_imod31 + 0.5) / 2.0);
    highp float ta_sellt33 = ta_imod31 < 7.5 ? ta_x28 : ta_y29;
    highp float ta_floor34 = floor(ta_imod31 * 0.5);
    highp float ta_sellt35 = ta_imod31 < 3.5 ? ta_y29 : (ta_imod31 < 11.5 ? ta_z30 : (ta_imod32 < 0.5 ? ta_x28 : ta_z30));
    return (ta_imod32 < 0.5 ? ta_sellt33 : -ta_sellt33) + (ta_floor34 - 2.0 * floor((ta_floor34 + 0.5) / 2.0) < 0.5 ? ta_sellt35 : -ta_sellt35);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x37, highp float ta_y38, highp float ta_z39, highp float ta_sm40)
{
    highp float ta_sub41 = ta_z39 - floor(ta_z39);
    highp float ta_sub42 = ta_y38 - floor(ta_y38);
    highp float ta_fade43 = ta_fade1(ta_sub42);
    highp float ta_sub44 = ta_x37 - floor(ta_x37);
    highp float ta_fade45 = ta_fade1(ta_sub44);
    highp float ta_cell46 = ta_cell3(ta_x37, ta_sm40);
    highp float ta_cell47 = ta_cell3(ta_y38, ta_sm40);
    highp float ta_add48 = ta_perm0(ta_cell46) + ta_cell47;
    highp float ta_cell49 = ta_cell3(ta_z39, ta_sm40);
    highp float ta_add50 = ta_perm0(ta_add48) + ta_cell49;
    highp float ta_add51 = ta_perm0(ta_cell46 + 1.0) + ta_cell47;
    highp float ta_add52 = ta_perm0(ta_add51) + ta_cell49;
    highp float ta_sub53 = ta_sub44 - 1.0;
    highp float ta_add54 = ta_perm0(ta_add48 + 1.0) + ta_cell49;
    highp float ta_sub55 = ta_sub42 - 1.0;
    highp float ta_add56 = ta_perm0(ta_add51 + 1.0) + ta_cell49;
    highp float ta_sub57 = ta_sub41 - 1.0;
    highp float ta_lerp58 = ta_lerp2(ta_fade43, ta_lerp2(ta_fade45, ta_grad4(ta_perm0(ta_add50 + 1.0), ta_sub44, ta_sub42, ta_sub57), ta_grad4(ta_perm0(ta_add52 + 1.0), ta_sub53, ta_sub42, ta_sub57)), ta_lerp2(ta_fade45, ta_grad4(ta_perm0(ta_add54 + 1.0), ta_sub44, ta_sub55, ta_sub57), ta_grad4(ta_perm0(ta_add56 + 1.0), ta_sub53, ta_sub55, ta_sub57)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub41), ta_lerp2(ta_fade43, ta_lerp2(ta_fade45, ta_grad4(ta_perm0(ta_add50), ta_sub44, ta_sub42, ta_sub41), ta_grad4(ta_perm0(ta_add52), ta_sub53, ta_sub42, ta_sub41)), ta_lerp2(ta_fade45, ta_grad4(ta_perm0(ta_add54), ta_sub44, ta_sub55, ta_sub41), ta_grad4(ta_perm0(ta_add56), ta_sub53, ta_sub55, ta_sub41))), ta_lerp58);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x60)
{
    highp float ta_floor61 = floor(ta_x60 * 0.6366197466850281 + 0.5);
    highp float ta_sub62 = ta_floor61 - 4.0 * floor(ta_floor61 * 0.25);
    highp float ta_sub63 = ta_x60 - ta_floor61 * 1.5703125 - ta_floor61 * 0.0004837512969970703 - ta_floor61 * 7.549790126404332e-08;
    highp float ta_mul64 = ta_sub63 * ta_sub63;
    highp float ta_add65 = ta_sub63 + ta_sub63 * ta_mul64 * (ta_mul64 * (ta_mul64 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add66 = 1.0 - ta_mul64 * 0.5 + ta_mul64 * ta_mul64 * (ta_mul64 * (ta_mul64 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub62 < 0.5 ? ta_add65 : (ta_sub62 < 1.5 ? ta_add66 : (ta_sub62 < 2.5 ? -ta_add65 : -ta_add66));
}

/* cos(x) as sin(x) one quadrant on */
highp float ta_cos7(highp float ta_x68)
{
    highp float ta_floor69 = floor(ta_x68 * 0.6366197466850281 + 0.5);
    highp float ta_add70 = ta_floor69 + 1.0;
    highp float ta_sub71 = ta_add70 - 4.0 * floor(ta_add70 * 0.25);
    highp float ta_sub72 = ta_x68 - ta_floor69 * 1.5703125 - ta_floor69 * 0.0004837512969970703 - ta_floor69 * 7.549790126404332e-08;
    highp float ta_mul73 = ta_sub72 * ta_sub72;
    highp float ta_add74 = ta_sub72 + ta_sub72 * ta_mul73 * (ta_mul73 * (ta_mul73 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add75 = 1.0 - ta_mul73 * 0.5 + ta_mul73 * ta_mul73 * (ta_mul73 * (ta_mul73 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub71 < 0.5 ? ta_add74 : (ta_sub71 < 1.5 ? ta_add75 : (ta_sub71 < 2.5 ? -ta_add74 : -ta_add75));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_mul77 = 6.283185307179586 * ntime;
    highp vec3 ta_vadd78 = ta_P + ((vec3(1.0, 0.0, 0.0) * ta_cos7(ta_mul77) + vec3(0.0, 0.0, 1.0) * ta_sin6(ta_mul77) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 ta_vscale79 = ta_vadd78 * 2.0;
    highp vec3 ta_vscale80 = ta_vscale79 * 2.0;
    highp vec3 ta_vscale81 = ta_vscale79 * 4.0;
    highp float ta_add82 = abs(ta_snoise5(ta_vscale79.x, ta_vscale79.y, ta_vscale79.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale80.x, ta_vscale80.y, ta_vscale80.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale81.x, ta_vscale81.y, ta_vscale81.z, 2.0));
    highp vec3 ta_vadd83 = (ta_vadd78 + vec3(ta_add82, ta_add82, ta_add82) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 ta_vscale84 = ta_vadd83 * 2.0;
    highp vec3 ta_vscale85 = ta_vadd83 * 4.0;
    highp float ta_add86 = abs(ta_snoise5(ta_vadd83.x, ta_vadd83.y, ta_vadd83.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale84.x, ta_vscale84.y, ta_vscale84.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale85.x, ta_vscale85.y, ta_vscale85.z, 2.0));
    highp vec3 ta_vscale87 = ta_vadd83 * 8.0;
    highp vec3 ta_vscale88 = ta_vadd83 * 16.0;
    highp float ta_mul89 = 0.9 * (ta_add86 + 0.125 * abs(ta_snoise5(ta_vscale87.x, ta_vscale87.y, ta_vscale87.z, 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale88.x, ta_vscale88.y, ta_vscale88.z, 4.0)));
    highp float ta_mul90 = 3.0 * min(max(ta_mul89 < 0.15 ? 0.0 : (ta_mul89 >= 1.1 ? 1.0 : (ta_mul89 - 0.15) / (1.1 - 0.15) * ((ta_mul89 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((ta_mul89 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float ta_min91 = min(floor(ta_mul90), 2.0);
    highp vec3 ta_vsellt92 = ta_min91 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min91 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 ta_vscale93 = ta_vsellt92 * (-0.5);
    highp vec3 ta_vsellt94 = ta_min91 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min91 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 ta_vsellt95 = ta_min91 < 1.0 ? vec3(0.25, 0.25, 0.28) : (ta_min91 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 ta_vsellt96 = ta_min91 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float ta_sub97 = ta_mul90 - ta_min91;
    highp vec3 ta_vscale98 = ((ta_vscale93 + ta_vsellt94 * 1.5 + ta_vsellt95 * (-1.5) + ta_vsellt96 * 0.5) * ta_sub97 + (ta_vsellt92 + ta_vsellt94 * (-2.5) + ta_vsellt95 * 2.0 + ta_vsellt96 * (-0.5))) * ta_sub97;
    highp vec3 ta_rgb9 = (ta_vscale98 + (ta_vscale93 + ta_vsellt95 * 0.5)) * ta_sub97 + ta_vsellt94;
    return ta_rgb9;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w102 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 ta_P100 = vec3(ta_w102.x, ta_w102.y, 0.0);
    highp vec3 ta_c101 = ta_color(ta_P100, ntime);
    highp vec3 ta_out10;
    ta_out10 = ta_c101;
    ta_frag = vec4(ta_out10, 1.0);
}
