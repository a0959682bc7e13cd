#version 300 es
/* texanim fragment shader flame (exact mode: the reference noise): generated, do not edit.
 * Draws the scene's view at 64 x 64 pixels (gl_FragCoord) in linear RGB,
 * as texanim render does; set the uniform ntime (frame i of 4: ntime = i / (N - 1)). */
precision highp float;
precision highp int;
#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

uniform highp float ntime;
out highp vec4 flame_frag;

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float flame_perm0(highp float flame_v11)
{
    highp float flame_imod12 = flame_v11 - 289.0 * floor((flame_v11 + 0.5) / 289.0);
    highp float flame_mul13 = (34.0 * flame_imod12 + 10.0) * flame_imod12;
    return flame_mul13 - 289.0 * floor((flame_mul13 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float flame_fade1(highp float flame_t15)
{
    return flame_t15 * flame_t15 * flame_t15 * (flame_t15 * (flame_t15 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float flame_lerp2(highp float flame_t17, highp float flame_a18, highp float flame_b19)
{
    return flame_a18 + flame_t17 * (flame_b19 - flame_a18);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float flame_cell3(highp float flame_v21, highp float flame_sm22)
{
    highp float flame_add23 = floor(flame_v21) + flame_sm22;
    highp float flame_sub24 = flame_add23 - 289.0 * floor(flame_add23 * 0.0034602076124567475);
    highp float flame_sellt25 = flame_sub24 < 0.0 ? flame_sub24 + 289.0 : flame_sub24;
    return flame_sellt25 < 288.5 ? flame_sellt25 : flame_sellt25 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float flame_grad4(highp float flame_h27, highp float flame_x28, highp float flame_y29, highp float flame_z30)
{
    highp float flame_imod31 = flame_h27 - 16.0 * floor((flame_h27 + 0.5) / 16.0);
    highp float flame_imod32 = flame_imod31 - 2.0 * floor((flame_imod31 + 0.5) / 2.0);
    highp float flame_sellt33 = flame_imod31 < 7.5 ? flame_x28 : flame_y29;
    highp float flame_floor34 = floor(flame_imod31 * 0.5);
    highp float flame_sellt35 = flame_imod31 < 3.5 ? flame_y29 : (flame_imod31 < 11.5 ? flame_z30 : (flame_imod32 < 0.5 ? flame_x28 : flame_z30));
    return (flame_imod32 < 0.5 ? flame_sellt33 : -flame_sellt33) + (flame_floor34 - 2.0 * floor((flame_floor34 + 0.5) / 2.0) < 0.5 ? flame_sellt35 : -flame_sellt35);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float flame_snoise5(highp float flame_x37, highp float flame_y38, highp float flame_z39, highp float flame_sm40)
{
    highp float flame_sub41 = flame_z39 - floor(flame_z39);
    highp float flame_sub42 = flame_y38 - floor(flame_y38);
    highp float flame_fade43 = flame_fade1(flame_sub42);
    highp float flame_sub44 = flame_x37 - floor(flame_x37);
    highp float flame_fade45 = flame_fade1(flame_sub44);
    highp float flame_cell46 = flame_cell3(flame_x37, flame_sm40);
    highp float flame_cell47 = flame_cell3(flame_y38, flame_sm40);
    highp float flame_add48 = flame_perm0(flame_cell46) + flame_cell47;
    highp float flame_cell49 = flame_cell3(flame_z39, flame_sm40);
    highp float flame_add50 = flame_perm0(flame_add48) + flame_cell49;
    highp float flame_add51 = flame_perm0(flame_cell46 + 1.0) + flame_cell47;
    highp float flame_add52 = flame_perm0(flame_add51) + flame_cell49;
    highp float flame_sub53 = flame_sub44 - 1.0;
    highp float flame_add54 = flame_perm0(flame_add48 + 1.0) + flame_cell49;
    highp float flame_sub55 = flame_sub42 - 1.0;
    highp float flame_add56 = flame_perm0(flame_add51 + 1.0) + flame_cell49;
    highp float flame_sub57 = flame_sub41 - 1.0;
    highp float flame_lerp58 = flame_lerp2(flame_fade43, flame_lerp2(flame_fade45, flame_grad4(flame_perm0(flame_add50 + 1.0), flame_sub44, flame_sub42, flame_sub57), flame_grad4(flame_perm0(flame_add52 + 1.0), flame_sub53, flame_sub42, flame_sub57)), flame_lerp2(flame_fade45, flame_grad4(flame_perm0(flame_add54 + 1.0), flame_sub44, flame_sub55, flame_sub57), flame_grad4(flame_perm0(flame_add56 + 1.0), flame_sub53, flame_sub55, flame_sub57)));
    return 0.96 * flame_lerp2(flame_fade1(flame_sub41), flame_lerp2(flame_fade43, flame_lerp2(flame_fade45, flame_grad4(flame_perm0(flame_add50), flame_sub44, flame_sub42, flame_sub41), flame_grad4(flame_perm0(flame_add52), flame_sub53, flame_sub42, flame_sub41)), flame_lerp2(flame_fade45, flame_grad4(flame_perm0(flame_add54), flame_sub44, flame_sub55, flame_sub41), flame_grad4(flame_perm0(flame_add56), flame_sub53, flame_sub55, flame_sub41))), flame_lerp58);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float flame_sin6(highp float flame_x60)
{
    highp float flame_floor61 = floor(flame_x60 * 0.6366197466850281 + 0.5);
    highp float flame_sub62 = flame_floor61 - 4.0 * floor(flame_floor61 * 0.25);
    highp float flame_sub63 = flame_x60 - flame_floor61 * 1.5703125 - flame_floor61 * 0.0004837512969970703 - flame_floor61 * 7.549790126404332e-08;
    highp float flame_mul64 = flame_sub63 * flame_sub63;
    highp float flame_add65 = flame_sub63 + flame_sub63 * flame_mul64 * (flame_mul64 * (flame_mul64 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float flame_add66 = 1.0 - flame_mul64 * 0.5 + flame_mul64 * flame_mul64 * (flame_mul64 * (flame_mul64 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub62 < 0.5 ? flame_add65 : (flame_sub62 < 1.5 ? flame_add66 : (flame_sub62 < 2.5 ? -flame_add65 : -flame_add66));
}

/* cos(x) as sin(x) one quadrant on */
highp float flame_cos7(highp float flame_x68)
{
    highp float flame_floor69 = floor(flame_x68 * 0.6366197466850281 + 0.5);
    highp float flame_add70 = flame_floor69 + 1.0;
    highp float flame_sub71 = flame_add70 - 4.0 * floor(flame_add70 * 0.25);
    highp float flame_sub72 = flame_x68 - flame_floor69 * 1.5703125 - flame_floor69 * 0.0004837512969970703 - flame_floor69 * 7.549790126404332e-08;
    highp float flame_mul73 = flame_sub72 * flame_sub72;
    highp float flame_add74 = flame_sub72 + flame_sub72 * flame_mul73 * (flame_mul73 * (flame_mul73 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float flame_add75 = 1.0 - flame_mul73 * 0.5 + flame_mul73 * flame_mul73 * (flame_mul73 * (flame_mul73 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return flame_sub71 < 0.5 ? flame_add74 : (flame_sub71 < 1.5 ? flame_add75 : (flame_sub71 < 2.5 ? -flame_add74 : -flame_add75));
}

highp vec3 flame_color(highp vec3 flame_P, highp float ntime)
{
    highp float flame_div77 = flame_P.x / 0.55;
    highp float flame_mul78 = 18.84955592153876 * ntime;
    highp vec3 flame_vadd79 = vec3(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * flame_cos7(flame_mul78))) + vec3(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * flame_sin6(flame_mul78))) + vec3(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    highp vec3 flame_vsub80 = flame_P - flame_vadd79;
    highp vec3 flame_vscale81 = flame_vsub80 * 4.0;
    highp float flame_snoise82 = flame_snoise5(flame_vscale81.x, flame_vscale81.y, flame_vscale81.z, 0.0);
    highp vec3 flame_vmul83 = (flame_vsub80 + vec3(flame_snoise82, flame_snoise82, flame_snoise82) * 0.05) * 3.0 * vec3(1.0, 0.5, 1.0);
    highp vec3 flame_vscale84 = flame_vmul83 * 2.0;
    highp vec3 flame_vscale85 = flame_vmul83 * 4.0;
    highp float flame_add86 = abs(flame_snoise5(flame_vmul83.x, flame_vmul83.y, flame_vmul83.z, 0.0)) + 0.5 * abs(flame_snoise5(flame_vscale84.x, flame_vscale84.y, flame_vscale84.z, 1.0)) + 0.25 * abs(flame_snoise5(flame_vscale85.x, flame_vscale85.y, flame_vscale85.z, 2.0));
    highp vec3 flame_vscale87 = flame_vmul83 * 8.0;
    highp vec3 flame_vscale88 = flame_vmul83 * 16.0;
    highp float flame_mul89 = 0.9 * (flame_add86 + 0.125 * abs(flame_snoise5(flame_vscale87.x, flame_vscale87.y, flame_vscale87.z, 3.0)) + 0.0625 * abs(flame_snoise5(flame_vscale88.x, flame_vscale88.y, flame_vscale88.z, 4.0)));
    highp float flame_mul90 = 5.0 * min(max(min(max(1.0 - (flame_P.y - (-1.0)) / 1.9 - flame_div77 * flame_div77 - flame_mul89, 0.0), 1.0), 0.0), 1.0);
    highp float flame_min91 = min(floor(flame_mul90), 4.0);
    highp vec3 flame_vsellt92 = flame_min91 < 2.0 ? vec3(0.0, 0.0, 0.0) : (flame_min91 < 3.0 ? vec3(0.35, 0.02, 0.0) : (flame_min91 < 4.0 ? vec3(0.85, 0.18, 0.01) : vec3(1.0, 0.55, 0.08)));
    highp vec3 flame_vscale93 = flame_vsellt92 * (-0.5);
    highp vec3 flame_vsellt94 = flame_min91 < 2.0 ? (flame_min91 < 1.0 ? vec3(0.0, 0.0, 0.0) : vec3(0.35, 0.02, 0.0)) : (flame_min91 < 3.0 ? vec3(0.85, 0.18, 0.01) : (flame_min91 < 4.0 ? vec3(1.0, 0.55, 0.08) : vec3(1.0, 0.9, 0.45)));
    highp vec3 flame_vsellt95 = flame_min91 < 2.0 ? (flame_min91 < 1.0 ? vec3(0.35, 0.02, 0.0) : vec3(0.85, 0.18, 0.01)) : (flame_min91 < 3.0 ? vec3(1.0, 0.55, 0.08) : (flame_min91 < 4.0 ? vec3(1.0, 0.9, 0.45) : vec3(1.0, 1.0, 0.9)));
    highp vec3 flame_vsellt96 = flame_min91 < 2.0 ? (flame_min91 < 1.0 ? vec3(0.85, 0.18, 0.01) : vec3(1.0, 0.55, 0.08)) : (flame_min91 < 3.0 ? vec3(1.0, 0.9, 0.45) : vec3(1.0, 1.0, 0.9));
    highp float flame_sub97 = flame_mul90 - flame_min91;
    highp vec3 flame_vscale98 = ((flame_vscale93 + flame_vsellt94 * 1.5 + flame_vsellt95 * (-1.5) + flame_vsellt96 * 0.5) * flame_sub97 + (flame_vsellt92 + flame_vsellt94 * (-2.5) + flame_vsellt95 * 2.0 + flame_vsellt96 * (-0.5))) * flame_sub97;
    highp vec3 flame_rgb9 = (flame_vscale98 + (flame_vscale93 + flame_vsellt95 * 0.5)) * flame_sub97 + flame_vsellt94;
    return flame_rgb9;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 flame_w102 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 flame_P100 = vec3(flame_w102.x, flame_w102.y, 0.0);
    highp vec3 flame_c101 = flame_color(flame_P100, ntime);
    highp vec3 flame_out10;
    flame_out10 = flame_c101;
    flame_frag = vec4(flame_out10, 1.0);
}
