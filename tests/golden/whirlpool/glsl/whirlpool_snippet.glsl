/* texanim GLSL snippet ta (exact mode: the reference noise): generated, do not edit.
 * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call
 *   highp float ta_value(highp vec3 P, highp float ntime)  the texture value
 *   highp vec3  ta_color(highp vec3 P, highp float ntime)  its linear RGB colour
 * with ntime the normalised time in [0,1]. Every name starts with ta_; the
 * exposed parameters are uniforms the host sets. Needs highp floats. */

#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)
#error "texanim needs highp floats in fragment shaders"
#endif

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v9)
{
    highp float ta_imod10 = ta_v9 - 289.0 * floor((ta_v9 + 0.5) / 289.0);
    highp float ta_mul11 = (34.0 * ta_imod10 + 10.0) * ta_imod10;
    return ta_mul11 - 289.0 * floor((ta_mul11 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t13)
{
    return ta_t13 * ta_t13 * ta_t13 * (ta_t13 * (ta_t13 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t15, highp float ta_a16, highp float ta_b17)
{
    return ta_a16 + ta_t15 * (ta_b17 - ta_a16);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v19, highp float ta_sm20)
{
    highp float ta_add21 = floor(ta_v19) + ta_sm20;
    highp float ta_sub22 = ta_add21 - 289.0 * floor(ta_add21 * 0.0034602076124567475);
    highp float ta_sellt23 = ta_sub22 < 0.0 ? ta_sub22 + 289.0 : ta_sub22;
    return ta_sellt23 < 288.5 ? ta_sellt23 : ta_sellt23 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h25, highp float ta_x26, highp float ta_y27, highp float ta_z28)
{
    highp float ta_imod29 = ta_h25 - 16.0 * floor((ta_h25 + 0.5) / 16.0);
    highp float ta_imod30 = ta_imod29 - 2.0 * floor((ta_imod29 + 0.5) / 2.0);
    highp float ta_sellt31 = ta_imod29 < 7.5 ? ta_x26 : ta_y27;
    highp float ta_floor32 = floor(ta_imod29 * 0.5);
    highp float ta_sellt33 = ta_imod29 < 3.5 ? ta_y27 : (ta_imod29 < 11.5 ? ta_z28 : (ta_imod30 < 0.5 ? ta_x26 : ta_z28));
    return (ta_imod30 < 0.5 ? ta_sellt31 : -ta_sellt31) + (ta_floor32 - 2.0 * floor((ta_floor32 + 0.5) / 2.0) < 0.5 ? ta_sellt33 : -ta_sellt33);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x35, highp float ta_y36, highp float ta_z37, highp float ta_sm38)
{
    highp float ta_sub39 = ta_z37 - floor(ta_z37);
    highp float ta_sub40 = ta_y36 - floor(ta_y36);
    highp float ta_fade41 = ta_fade1(ta_sub40);
    highp float ta_sub42 = ta_x35 - floor(ta_x35);
    highp float ta_fade43 = ta_fade1(ta_sub42);
    highp float ta_cell44 = ta_cell3(ta_x35, ta_sm38);
    highp float ta_cell45 = ta_cell3(ta_y36, ta_sm38);
    highp float ta_add46 = ta_perm0(ta_cell44) + ta_cell45;
    highp float ta_cell47 = ta_cell3(ta_z37, ta_sm38);
    highp float ta_add48 = ta_perm0(ta_add46) + ta_cell47;
    highp float ta_add49 = ta_perm0(ta_cell44 + 1.0) + ta_cell45;
    highp float ta_add50 = ta_perm0(ta_add49) + ta_cell47;
    highp float ta_sub51 = ta_sub42 - 1.0;
    highp float ta_add52 = ta_perm0(ta_add46 + 1.0) + ta_cell47;
    highp float ta_sub53 = ta_sub40 - 1.0;
    highp float ta_add54 = ta_perm0(ta_add49 + 1.0) + ta_cell47;
    highp float ta_sub55 = ta_sub39 - 1.0;
    highp float ta_lerp56 = ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48 + 1.0), ta_sub42, ta_sub40, ta_sub55), ta_grad4(ta_perm0(ta_add50 + 1.0), ta_sub51, ta_sub40, ta_sub55)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52 + 1.0), ta_sub42, ta_sub53, ta_sub55), ta_grad4(ta_perm0(ta_add54 + 1.0), ta_sub51, ta_sub53, ta_sub55)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub39), ta_lerp2(ta_fade41, ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add48), ta_sub42, ta_sub40, ta_sub39), ta_grad4(ta_perm0(ta_add50), ta_sub51, ta_sub40, ta_sub39)), ta_lerp2(ta_fade43, ta_grad4(ta_perm0(ta_add52), ta_sub42, ta_sub53, ta_sub39), ta_grad4(ta_perm0(ta_add54), ta_sub51, ta_sub53, ta_sub39))), ta_lerp56);
}

highp float ta_value(highp vec3 ta_P, highp float ntime)
{
    highp float ta_dot58 = ta_P.x * vec3(1.0, 0.0, 0.0).x + ta_P.y * vec3(1.0, 0.0, 0.0).y + ta_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float ta_dot59 = ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float ta_div60 = 1.0 / (1.0 + (ta_dot58 * ta_dot58 + ta_dot59 * ta_dot59) / 0.2025);
    highp float ta_exp61 = exp(0.3 * ntime * ta_div60);
    highp float ta_mul62 = 9.42477796076938 * ntime * ta_div60;
    highp float ta_cos63 = cos(ta_mul62);
    highp float ta_sin64 = sin(ta_mul62);
    highp vec3 ta_vadd65 = ta_P + (vec3(1.0, 0.0, 0.0) * (ta_exp61 * (ta_dot58 * ta_cos63 + ta_dot59 * ta_sin64) - ta_dot58) + vec3(0.0, 1.0, 0.0) * (ta_exp61 * (ta_dot59 * ta_cos63 - ta_dot58 * ta_sin64) - ta_dot59));
    highp vec3 ta_vadd66 = ta_vadd65 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale67 = ta_vadd66 * 2.0;
    highp vec3 ta_vscale68 = ta_vadd66 * 4.0;
    highp float ta_add69 = abs(ta_snoise5(ta_vadd66.x, ta_vadd66.y, ta_vadd66.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale67.x, ta_vscale67.y, ta_vscale67.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale68.x, ta_vscale68.y, ta_vscale68.z, 2.0));
    highp vec3 ta_vscale70 = ta_vadd66 * 8.0;
    highp float ta_v6 = 0.5 + 0.5 * sin(min(max(6.0 * (ta_vadd65.x * vec3(1.0, 0.0, 0.0).x + ta_vadd65.y * vec3(1.0, 0.0, 0.0).y + ta_vadd65.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (ta_add69 + 0.125 * abs(ta_snoise5(ta_vscale70.x, ta_vscale70.y, ta_vscale70.z, 3.0)))), (-1e+15)), 1e+15));
    return ta_v6;
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_dot72 = ta_P.x * vec3(1.0, 0.0, 0.0).x + ta_P.y * vec3(1.0, 0.0, 0.0).y + ta_P.z * vec3(1.0, 0.0, 0.0).z;
    highp float ta_dot73 = ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z;
    highp float ta_div74 = 1.0 / (1.0 + (ta_dot72 * ta_dot72 + ta_dot73 * ta_dot73) / 0.2025);
    highp float ta_exp75 = exp(0.3 * ntime * ta_div74);
    highp float ta_mul76 = 9.42477796076938 * ntime * ta_div74;
    highp float ta_cos77 = cos(ta_mul76);
    highp float ta_sin78 = sin(ta_mul76);
    highp vec3 ta_vadd79 = ta_P + (vec3(1.0, 0.0, 0.0) * (ta_exp75 * (ta_dot72 * ta_cos77 + ta_dot73 * ta_sin78) - ta_dot72) + vec3(0.0, 1.0, 0.0) * (ta_exp75 * (ta_dot73 * ta_cos77 - ta_dot72 * ta_sin78) - ta_dot73));
    highp vec3 ta_vadd80 = ta_vadd79 * 2.0 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale81 = ta_vadd80 * 2.0;
    highp vec3 ta_vscale82 = ta_vadd80 * 4.0;
    highp float ta_add83 = abs(ta_snoise5(ta_vadd80.x, ta_vadd80.y, ta_vadd80.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale81.x, ta_vscale81.y, ta_vscale81.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale82.x, ta_vscale82.y, ta_vscale82.z, 2.0));
    highp vec3 ta_vscale84 = ta_vadd80 * 8.0;
    highp float ta_add85 = 0.5 + 0.5 * sin(min(max(6.0 * (ta_vadd79.x * vec3(1.0, 0.0, 0.0).x + ta_vadd79.y * vec3(1.0, 0.0, 0.0).y + ta_vadd79.z * vec3(1.0, 0.0, 0.0).z + 0.8 * (ta_add83 + 0.125 * abs(ta_snoise5(ta_vscale84.x, ta_vscale84.y, ta_vscale84.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_mul86 = 4.0 * min(max(ta_add85, 0.0), 1.0);
    highp float ta_min87 = min(floor(ta_mul86), 3.0);
    highp vec3 ta_vsellt88 = ta_min87 < 2.0 ? vec3(0.0, 0.05, 0.15) : (ta_min87 < 3.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6));
    highp vec3 ta_vscale89 = ta_vsellt88 * (-0.5);
    highp vec3 ta_vsellt90 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? vec3(0.0, 0.05, 0.15) : vec3(0.0, 0.2, 0.4)) : (ta_min87 < 3.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9));
    highp vec3 ta_vsellt91 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? vec3(0.0, 0.2, 0.4) : vec3(0.1, 0.45, 0.6)) : (ta_min87 < 3.0 ? vec3(0.6, 0.85, 0.9) : vec3(0.95, 1.0, 1.0));
    highp vec3 ta_vsellt92 = ta_min87 < 2.0 ? (ta_min87 < 1.0 ? vec3(0.1, 0.45, 0.6) : vec3(0.6, 0.85, 0.9)) : vec3(0.95, 1.0, 1.0);
    highp float ta_sub93 = ta_mul86 - ta_min87;
    highp vec3 ta_vscale94 = ((ta_vscale89 + ta_vsellt90 * 1.5 + ta_vsellt91 * (-1.5) + ta_vsellt92 * 0.5) * ta_sub93 + (ta_vsellt88 + ta_vsellt90 * (-2.5) + ta_vsellt91 * 2.0 + ta_vsellt92 * (-0.5))) * ta_sub93;
    highp vec3 ta_rgb7 = (ta_vscale94 + (ta_vscale89 + ta_vsellt91 * 0.5)) * ta_sub93 + ta_vsellt90;
    return ta_rgb7;
}

