/* texanim OSL include ta (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float ta_value(point P, float ntime, ...)  the texture value
 *   color ta_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with ta_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v8)
{
    float ta_imod9 = ta_v8 - 289.0 * floor((ta_v8 + 0.5) / 289.0);
    float ta_mul10 = (34.0 * ta_imod9 + 10.0) * ta_imod9;
    return ta_mul10 - 289.0 * floor((ta_mul10 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t12)
{
    return ta_t12 * ta_t12 * ta_t12 * (ta_t12 * (ta_t12 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t14, float ta_a15, float ta_b16)
{
    return ta_a15 + ta_t14 * (ta_b16 - ta_a15);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v18, float ta_sm19)
{
    float ta_add20 = floor(ta_v18) + ta_sm19;
    float ta_sub21 = ta_add20 - 289.0 * floor(ta_add20 * 0.0034602076124567475);
    float ta_sellt22 = ta_sub21 < 0.0 ? ta_sub21 + 289.0 : ta_sub21;
    return ta_sellt22 < 288.5 ? ta_sellt22 : ta_sellt22 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h24, float ta_x25, float ta_y26, float ta_z27)
{
    float ta_imod28 = ta_h24 - 16.0 * floor((ta_h24 + 0.5) / 16.0);
    float ta_imod29 = ta_imod28 - 2.0 * floor((ta_imod28 + 0.5) / 2.0);
    float ta_sellt30 = ta_imod28 < 7.5 ? ta_x25 : ta_y26;
    float ta_floor31 = floor(ta_imod28 * 0.5);
    float ta_sellt32 = ta_imod28 < 3.5 ? ta_y26 : (ta_imod28 < 11.5 ? ta_z27 : (ta_imod29 < 0.5 ? ta_x25 : ta_z27));
    return (ta_imod29 < 0.5 ? ta_sellt30 : -ta_sellt30) + (ta_floor31 - 2.0 * floor((ta_floor31 + 0.5) / 2.0) < 0.5 ? ta_sellt32 : -ta_sellt32);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x34, float ta_y35, float ta_z36, float ta_sm37)
{
    float ta_sub38 = ta_z36 - floor(ta_z36);
    float ta_sub39 = ta_y35 - floor(ta_y35);
    float ta_fade40 = ta_fade1(ta_sub39);
    float ta_sub41 = ta_x34 - floor(ta_x34);
    float ta_fade42 = ta_fade1(ta_sub41);
    float ta_cell43 = ta_cell3(ta_x34, ta_sm37);
    float ta_cell44 = ta_cell3(ta_y35, ta_sm37);
    float ta_add45 = ta_perm0(ta_cell43) + ta_cell44;
    float ta_cell46 = ta_cell3(ta_z36, ta_sm37);
    float ta_add47 = ta_perm0(ta_add45) + ta_cell46;
    float ta_add48 = ta_perm0(ta_cell43 + 1.0) + ta_cell44;
    float ta_add49 = ta_perm0(ta_add48) + ta_cell46;
    float ta_sub50 = ta_sub41 - 1.0;
    float ta_add51 = ta_perm0(ta_add45 + 1.0) + ta_cell46;
    float ta_sub52 = ta_sub39 - 1.0;
    float ta_add53 = ta_perm0(ta_add48 + 1.0) + ta_cell46;
    float ta_sub54 = ta_sub38 - 1.0;
    float ta_lerp55 = ta_lerp2(ta_fade40, ta_lerp2(ta_fade42, ta_grad4(ta_perm0(ta_add47 + 1.0), ta_sub41, ta_sub39, ta_sub54), ta_grad4(ta_perm0(ta_add49 + 1.0), ta_sub50, ta_sub39, ta_sub54)), ta_lerp2(ta_fade42, ta_grad4(ta_perm0(ta_add51 + 1.0), ta_sub41, ta_sub52, ta_sub54), ta_grad4(ta_perm0(ta_add53 + 1.0), ta_sub50, ta_sub52, ta_sub54)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub38), ta_lerp2(ta_fade40, ta_lerp2(ta_fade42, ta_grad4(ta_perm0(ta_add47), ta_sub41, ta_sub39, ta_sub38), ta_grad4(ta_perm0(ta_add49), ta_sub50, ta_sub39, ta_sub38)), ta_lerp2(ta_fade42, ta_grad4(ta_perm0(ta_add51), ta_sub41, ta_sub52, ta_sub38), ta_grad4(ta_perm0(ta_add53), ta_sub50, ta_sub52, ta_sub38))), ta_lerp55);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float ta_sin6(float ta_x57)
{
    float ta_floor58 = floor(ta_x57 * 0.6366197466850281 + 0.5);
    float ta_sub59 = ta_floor58 - 4.0 * floor(ta_floor58 * 0.25);
    float ta_sub60 = ta_x57 - ta_floor58 * 1.5703125 - ta_floor58 * 0.0004837512969970703 - ta_floor58 * 7.549790126404332e-08;
    float ta_mul61 = ta_sub60 * ta_sub60;
    float ta_add62 = ta_sub60 + ta_sub60 * ta_mul61 * (ta_mul61 * (ta_mul61 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float ta_add63 = 1.0 - ta_mul61 * 0.5 + ta_mul61 * ta_mul61 * (ta_mul61 * (ta_mul61 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub59 < 0.5 ? ta_add62 : (ta_sub59 < 1.5 ? ta_add63 : (ta_sub59 < 2.5 ? -ta_add62 : -ta_add63));
}

/* cos(x) as sin(x) one quadrant on */
float ta_cos7(float ta_x65)
{
    float ta_floor66 = floor(ta_x65 * 0.6366197466850281 + 0.5);
    float ta_add67 = ta_floor66 + 1.0;
    float ta_sub68 = ta_add67 - 4.0 * floor(ta_add67 * 0.25);
    float ta_sub69 = ta_x65 - ta_floor66 * 1.5703125 - ta_floor66 * 0.0004837512969970703 - ta_floor66 * 7.549790126404332e-08;
    float ta_mul70 = ta_sub69 * ta_sub69;
    float ta_add71 = ta_sub69 + ta_sub69 * ta_mul70 * (ta_mul70 * (ta_mul70 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float ta_add72 = 1.0 - ta_mul70 * 0.5 + ta_mul70 * ta_mul70 * (ta_mul70 * (ta_mul70 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub68 < 0.5 ? ta_add71 : (ta_sub68 < 1.5 ? ta_add72 : (ta_sub68 < 2.5 ? -ta_add71 : -ta_add72));
}

float ta_value(
    point ta_P,
    float ntime)
{
    float ta_div77 = ta_P[0] / 0.55;
    float ta_mul78 = 18.84955592153876 * ntime;
    point ta_vadd79 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * ta_cos7(ta_mul78))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * ta_sin6(ta_mul78))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point ta_vsub80 = ta_P - ta_vadd79;
    point ta_vscale81 = ta_vsub80 * 4.0;
    float ta_snoise82 = ta_snoise5(ta_vscale81[0], ta_vscale81[1], ta_vscale81[2], 0.0);
    point ta_vmul83 = (ta_vsub80 + point(ta_snoise82, ta_snoise82, ta_snoise82) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point ta_vscale84 = ta_vmul83 * 2.0;
    point ta_vscale85 = ta_vmul83 * 4.0;
    float ta_add86 = abs(ta_snoise5(ta_vmul83[0], ta_vmul83[1], ta_vmul83[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale84[0], ta_vscale84[1], ta_vscale84[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale85[0], ta_vscale85[1], ta_vscale85[2], 2.0));
    point ta_vscale87 = ta_vmul83 * 8.0;
    point ta_vscale88 = ta_vmul83 * 16.0;
    float ta_mul89 = 0.9 * (ta_add86 + 0.125 * abs(ta_snoise5(ta_vscale87[0], ta_vscale87[1], ta_vscale87[2], 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale88[0], ta_vscale88[1], ta_vscale88[2], 4.0)));
    float ta_v74 = min(max(1.0 - (ta_P[1] - (-1.0)) / 1.9 - ta_div77 * ta_div77 - ta_mul89, 0.0), 1.0);
    return ta_v74;
}

color ta_color(
    point ta_P,
    float ntime)
{
    float ta_div91 = ta_P[0] / 0.55;
    float ta_mul92 = 18.84955592153876 * ntime;
    point ta_vadd93 = point(1.0, 0.0, 0.0) * (0.05 * (1.0 - 0.2 * ta_cos7(ta_mul92))) + point(0.0, 0.0, 1.0) * (0.05 * (0.0 - 0.2 * ta_sin6(ta_mul92))) + point(0.0, (-1.0), 0.0) * -(1.5 * ntime);
    point ta_vsub94 = ta_P - ta_vadd93;
    point ta_vscale95 = ta_vsub94 * 4.0;
    float ta_snoise96 = ta_snoise5(ta_vscale95[0], ta_vscale95[1], ta_vscale95[2], 0.0);
    point ta_vmul97 = (ta_vsub94 + point(ta_snoise96, ta_snoise96, ta_snoise96) * 0.05) * 3.0 * point(1.0, 0.5, 1.0);
    point ta_vscale98 = ta_vmul97 * 2.0;
    point ta_vscale99 = ta_vmul97 * 4.0;
    float ta_add100 = abs(ta_snoise5(ta_vmul97[0], ta_vmul97[1], ta_vmul97[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale98[0], ta_vscale98[1], ta_vscale98[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale99[0], ta_vscale99[1], ta_vscale99[2], 2.0));
    point ta_vscale101 = ta_vmul97 * 8.0;
    point ta_vscale102 = ta_vmul97 * 16.0;
    float ta_mul103 = 0.9 * (ta_add100 + 0.125 * abs(ta_snoise5(ta_vscale101[0], ta_vscale101[1], ta_vscale101[2], 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale102[0], ta_vscale102[1], ta_vscale102[2], 4.0)));
    float ta_mul104 = 5.0 * min(max(min(max(1.0 - (ta_P[1] - (-1.0)) / 1.9 - ta_div91 * ta_div91 - ta_mul103, 0.0), 1.0), 0.0), 1.0);
    float ta_min105 = min(floor(ta_mul104), 4.0);
    point ta_vsellt106 = ta_min105 < 2.0 ? point(0.0, 0.0, 0.0) : (ta_min105 < 3.0 ? point(0.35, 0.02, 0.0) : (ta_min105 < 4.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)));
    point ta_vscale107 = ta_vsellt106 * (-0.5);
    point ta_vsellt108 = ta_min105 < 2.0 ? (ta_min105 < 1.0 ? point(0.0, 0.0, 0.0) : point(0.35, 0.02, 0.0)) : (ta_min105 < 3.0 ? point(0.85, 0.18, 0.01) : (ta_min105 < 4.0 ? point(1.0, 0.55, 0.08) : point(1.0, 0.9, 0.45)));
    point ta_vsellt109 = ta_min105 < 2.0 ? (ta_min105 < 1.0 ? point(0.35, 0.02, 0.0) : point(0.85, 0.18, 0.01)) : (ta_min105 < 3.0 ? point(1.0, 0.55, 0.08) : (ta_min105 < 4.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9)));
    point ta_vsellt110 = ta_min105 < 2.0 ? (ta_min105 < 1.0 ? point(0.85, 0.18, 0.01) : point(1.0, 0.55, 0.08)) : (ta_min105 < 3.0 ? point(1.0, 0.9, 0.45) : point(1.0, 1.0, 0.9));
    float ta_sub111 = ta_mul104 - ta_min105;
    point ta_vscale112 = ((ta_vscale107 + ta_vsellt108 * 1.5 + ta_vsellt109 * (-1.5) + ta_vsellt110 * 0.5) * ta_sub111 + (ta_vsellt106 + ta_vsellt108 * (-2.5) + ta_vsellt109 * 2.0 + ta_vsellt110 * (-0.5))) * ta_sub111;
    point ta_rgb75 = (ta_vscale112 + (ta_vscale107 + ta_vsellt109 * 0.5)) * ta_sub111 + ta_vsellt108;
    color ta_c76 = color(ta_rgb75[0], ta_rgb75[1], ta_rgb75[2]);
    return ta_c76;
}

