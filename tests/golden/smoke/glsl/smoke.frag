#version 300 es
/* texanim fragment shader smoke (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 smoke_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float smoke_perm0(highp float smoke_v11)
{
    highp float smoke_imod12 = smoke_v11 - 289.0 * floor((smoke_v11 + 0.5) / 289.0);
    highp float smoke_mul13 = (34.0 * smoke_imod12 + 10.0) * smoke_imod12;
    return smoke_mul13 - 289.0 * floor((smoke_mul13 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float smoke_fade1(highp float smoke_t15)
{
    return smoke_t15 * smoke_t15 * smoke_t15 * (smoke_t15 * (smoke_t15 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float smoke_lerp2(highp float smoke_t17, highp float smoke_a18, highp float smoke_b19)
{
    return smoke_a18 + smoke_t17 * (smoke_b19 - smoke_a18);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float smoke_cell3(highp float smoke_v21, highp float smoke_sm22)
{
    highp float smoke_add23 = floor(smoke_v21) + smoke_sm22;
    highp float smoke_sub24 = smoke_add23 - 289.0 * floor(smoke_add23 * 0.0034602076124567475);
    highp float smoke_sellt25 = smoke_sub24 < 0.0 ? smoke_sub24 + 289.0 : smoke_sub24;
    return smoke_sellt25 < 288.5 ? smoke_sellt25 : smoke_sellt25 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float smoke_grad4(highp float smoke_h27, highp float smoke_x28, highp float smoke_y29, highp float smoke_z30)
{
    highp float smoke_imod31 = smoke_h27 - 16.0 * floor((smoke_h27 + 0.5) / 16.0);
    highp float smoke_imod32 = smoke_imod31 - 2.0 * floor((smoke_imod31 + 0.5) / 2.0);
    highp float smoke_sellt33 = smoke_imod31 < 7.5 ? smoke_x28 : smoke_y29;
    highp float smoke_floor34 = floor(smoke_imod31 * 0.5);
    highp float smoke_sellt35 = smoke_imod31 < 3.5 ? smoke_y29 : (smoke_imod31 < 11.5 ? smoke_z30 : (smoke_imod32 < 0.5 ? smoke_x28 : smoke_z30));
    return (smoke_imod32 < 0.5 ? smoke_sellt33 : -smoke_sellt33) + (smoke_floor34 - 2.0 * floor((smoke_floor34 + 0.5) / 2.0) < 0.5 ? smoke_sellt35 : -smoke_sellt35);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float smoke_snoise5(highp float smoke_x37, highp float smoke_y38, highp float smoke_z39, highp float smoke_sm40)
{
    highp float smoke_sub41 = smoke_z39 - floor(smoke_z39);
    highp float smoke_sub42 = smoke_y38 - floor(smoke_y38);
    highp float smoke_fade43 = smoke_fade1(smoke_sub42);
    highp float smoke_sub44 = smoke_x37 - floor(smoke_x37);
    highp float smoke_fade45 = smoke_fade1(smoke_sub44);
    highp float smoke_cell46 = smoke_cell3(smoke_x37, smoke_sm40);
    highp float smoke_cell47 = smoke_cell3(smoke_y38, smoke_sm40);
    highp float smoke_add48 = smoke_perm0(smoke_cell46) + smoke_cell47;
    highp float smoke_cell49 = smoke_cell3(smoke_z39, smoke_sm40);
    highp float smoke_add50 = smoke_perm0(smoke_add48) + smoke_cell49;
    highp float smoke_add51 = smoke_perm0(smoke_cell46 + 1.0) + smoke_cell47;
    highp float smoke_add52 = smoke_perm0(smoke_add51) + smoke_cell49;
    highp float smoke_sub53 = smoke_sub44 - 1.0;
    highp float smoke_add54 = smoke_perm0(smoke_add48 + 1.0) + smoke_cell49;
    highp float smoke_sub55 = smoke_sub42 - 1.0;
    highp float smoke_add56 = smoke_perm0(smoke_add51 + 1.0) + smoke_cell49;
    highp float smoke_sub57 = smoke_sub41 - 1.0;
    highp float smoke_lerp58 = smoke_lerp2(smoke_fade43, smoke_lerp2(smoke_fade45, smoke_grad4(smoke_perm0(smoke_add50 + 1.0), smoke_sub44, smoke_sub42, smoke_sub57), smoke_grad4(smoke_perm0(smoke_add52 + 1.0), smoke_sub53, smoke_sub42, smoke_sub57)), smoke_lerp2(smoke_fade45, smoke_grad4(smoke_perm0(smoke_add54 + 1.0), smoke_sub44, smoke_sub55, smoke_sub57), smoke_grad4(smoke_perm0(smoke_add56 + 1.0), smoke_sub53, smoke_sub55, smoke_sub57)));
    return 0.96 * smoke_lerp2(smoke_fade1(smoke_sub41), smoke_lerp2(smoke_fade43, smoke_lerp2(smoke_fade45, smoke_grad4(smoke_perm0(smoke_add50), smoke_sub44, smoke_sub42, smoke_sub41), smoke_grad4(smoke_perm0(smoke_add52), smoke_sub53, smoke_sub42, smoke_sub41)), smoke_lerp2(smoke_fade45, smoke_grad4(smoke_perm0(smoke_add54), smoke_sub44, smoke_sub55, smoke_sub41), smoke_grad4(smoke_perm0(smoke_add56), smoke_sub53, smoke_sub55, smoke_sub41))), smoke_lerp58);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float smoke_sin6(highp float smoke_x60)
{
    highp float smoke_floor61 = floor(smoke_x60 * 0.6366197466850281 + 0.5);
    highp float smoke_sub62 = smoke_floor61 - 4.0 * floor(smoke_floor61 * 0.25);
    highp float smoke_sub63 = smoke_x60 - smoke_floor61 * 1.5703125 - smoke_floor61 * 0.0004837512969970703 - smoke_floor61 * 7.549790126404332e-08;
    highp float smoke_mul64 = smoke_sub63 * smoke_sub63;
    highp float smoke_add65 = smoke_sub63 + smoke_sub63 * smoke_mul64 * (smoke_mul64 * (smoke_mul64 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float smoke_add66 = 1.0 - smoke_mul64 * 0.5 + smoke_mul64 * smoke_mul64 * (smoke_mul64 * (smoke_mul64 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub62 < 0.5 ? smoke_add65 : (smoke_sub62 < 1.5 ? smoke_add66 : (smoke_sub62 < 2.5 ? -smoke_add65 : -smoke_add66));
}

/* cos(x) as sin(x) one quadrant on */
highp float smoke_cos7(highp float smoke_x68)
{
    highp float smoke_floor69 = floor(smoke_x68 * 0.6366197466850281 + 0.5);
    highp float smoke_add70 = smoke_floor69 + 1.0;
    highp float smoke_sub71 = smoke_add70 - 4.0 * floor(smoke_add70 * 0.25);
    highp float smoke_sub72 = smoke_x68 - smoke_floor69 * 1.5703125 - smoke_floor69 * 0.0004837512969970703 - smoke_floor69 * 7.549790126404332e-08;
    highp float smoke_mul73 = smoke_sub72 * smoke_sub72;
    highp float smoke_add74 = smoke_sub72 + smoke_sub72 * smoke_mul73 * (smoke_mul73 * (smoke_mul73 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float smoke_add75 = 1.0 - smoke_mul73 * 0.5 + smoke_mul73 * smoke_mul73 * (smoke_mul73 * (smoke_mul73 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return smoke_sub71 < 0.5 ? smoke_add74 : (smoke_sub71 < 1.5 ? smoke_add75 : (smoke_sub71 < 2.5 ? -smoke_add74 : -smoke_add75));
}

highp vec3 smoke_color(highp vec3 smoke_P, highp float ntime)
{
    highp float smoke_mul77 = 6.283185307179586 * ntime;
    highp vec3 smoke_vadd78 = smoke_P + ((vec3(1.0, 0.0, 0.0) * smoke_cos7(smoke_mul77) + vec3(0.0, 0.0, 1.0) * smoke_sin6(smoke_mul77) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 smoke_vscale79 = smoke_vadd78 * 2.0;
    highp vec3 smoke_vscale80 = smoke_vscale79 * 2.0;
    highp vec3 smoke_vscale81 = smoke_vscale79 * 4.0;
    highp float smoke_add82 = abs(smoke_snoise5(smoke_vscale79.x, smoke_vscale79.y, smoke_vscale79.z, 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale80.x, smoke_vscale80.y, smoke_vscale80.z, 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale81.x, smoke_vscale81.y, smoke_vscale81.z, 2.0));
    highp vec3 smoke_vadd83 = (smoke_vadd78 + vec3(smoke_add82, smoke_add82, smoke_add82) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 smoke_vscale84 = smoke_vadd83 * 2.0;
    highp vec3 smoke_vscale85 = smoke_vadd83 * 4.0;
    highp float smoke_add86 = abs(smoke_snoise5(smoke_vadd83.x, smoke_vadd83.y, smoke_vadd83.z, 0.0)) + 0.5 * abs(smoke_snoise5(smoke_vscale84.x, smoke_vscale84.y, smoke_vscale84.z, 1.0)) + 0.25 * abs(smoke_snoise5(smoke_vscale85.x, smoke_vscale85.y, smoke_vscale85.z, 2.0));
    highp vec3 smoke_vscale87 = smoke_vadd83 * 8.0;
    highp vec3 smoke_vscale88 = smoke_vadd83 * 16.0;
    highp float smoke_mul89 = 0.9 * (smoke_add86 + 0.125 * abs(smoke_snoise5(smoke_vscale87.x, smoke_vscale87.y, smoke_vscale87.z, 3.0)) + 0.0625 * abs(smoke_snoise5(smoke_vscale88.x, smoke_vscale88.y, smoke_vscale88.z, 4.0)));
    highp float smoke_mul90 = 3.0 * min(max(smoke_mul89 < 0.15 ? 0.0 : (smoke_mul89 >= 1.1 ? 1.0 : (smoke_mul89 - 0.15) / (1.1 - 0.15) * ((smoke_mul89 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((smoke_mul89 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float smoke_min91 = min(floor(smoke_mul90), 2.0);
    highp vec3 smoke_vsellt92 = smoke_min91 < 1.0 ? vec3(0.02, 0.02, 0.03) : (smoke_min91 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 smoke_vscale93 = smoke_vsellt92 * (-0.5);
    highp vec3 smoke_vsellt94 = smoke_min91 < 1.0 ? vec3(0.02, 0.02, 0.03) : (smoke_min91 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 smoke_vsellt95 = smoke_min91 < 1.0 ? vec3(0.25, 0.25, 0.28) : (smoke_min91 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 smoke_vsellt96 = smoke_min91 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float smoke_sub97 = smoke_mul90 - smoke_min91;
    highp vec3 smoke_vscale98 = ((smoke_vscale93 + smoke_vsellt94 * 1.5 + smoke_vsellt95 * (-1.5) + smoke_vsellt96 * 0.5) * smoke_sub97 + (smoke_vsellt92 + smoke_vsellt94 * (-2.5) + smoke_vsellt95 * 2.0 + smoke_vsellt96 * (-0.5))) * smoke_sub97;
    highp vec3 smoke_rgb9 = (smoke_vscale98 + (smoke_vscale93 + smoke_vsellt95 * 0.5)) * smoke_sub97 + smoke_vsellt94;
    return smoke_rgb9;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 smoke_w102 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 smoke_P100 = vec3(smoke_w102.x, smoke_w102.y, 0.0);
    highp vec3 smoke_c101 = smoke_color(smoke_P100, ntime);
    highp vec3 smoke_out10;
    smoke_out10 = smoke_c101;
    smoke_frag = vec4(smoke_out10, 1.0);
}
