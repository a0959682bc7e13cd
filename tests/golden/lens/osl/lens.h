/* texanim OSL include ta (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float ta_value(point P, float ntime, ...)  the texture value
 *   color ta_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with ta_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float ta_perm0(float ta_v7)
{
    float ta_imod8 = ta_v7 - 289.0 * floor((ta_v7 + 0.5) / 289.0);
    float ta_mul9 = (34.0 * ta_imod8 + 10.0) * ta_imod8;
    return ta_mul9 - 289.0 * floor((ta_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float ta_fade1(float ta_t11)
{
    return ta_t11 * ta_t11 * ta_t11 * (ta_t11 * (ta_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float ta_lerp2(float ta_t13, float ta_a14, float ta_b15)
{
    return ta_a14 + ta_t13 * (ta_b15 - ta_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float ta_cell3(float ta_v17, float ta_sm18)
{
    float ta_add19 = floor(ta_v17) + ta_sm18;
    float ta_sub20 = ta_add19 - 289.0 * floor(ta_add19 * 0.0034602076124567475);
    float ta_sellt21 = ta_sub20 < 0.0 ? ta_sub20 + 289.0 : ta_sub20;
    return ta_sellt21 < 288.5 ? ta_sellt21 : ta_sellt21 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float ta_grad4(float ta_h23, float ta_x24, float ta_y25, float ta_z26)
{
    float ta_imod27 = ta_h23 - 16.0 * floor((ta_h23 + 0.5) / 16.0);
    float ta_imod28 = ta_imod27 - 2.0 * floor((ta_imod27 + 0.5) / 2.0);
    float ta_sellt29 = ta_imod27 < 7.5 ? ta_x24 : ta_y25;
    float ta_floor30 = floor(ta_imod27 * 0.5);
    float ta_sellt31 = ta_imod27 < 3.5 ? ta_y25 : (ta_imod27 < 11.5 ? ta_z26 : (ta_imod28 < 0.5 ? ta_x24 : ta_z26));
    return (ta_imod28 < 0.5 ? ta_sellt29 : -ta_sellt29) + (ta_floor30 - 2.0 * floor((ta_floor30 + 0.5) / 2.0) < 0.5 ? ta_sellt31 : -ta_sellt31);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float ta_snoise5(float ta_x33, float ta_y34, float ta_z35, float ta_sm36)
{
    float ta_sub37 = ta_z35 - floor(ta_z35);
    float ta_sub38 = ta_y34 - floor(ta_y34);
    float ta_fade39 = ta_fade1(ta_sub38);
    float ta_sub40 = ta_x33 - floor(ta_x33);
    float ta_fade41 = ta_fade1(ta_sub40);
    float ta_cell42 = ta_cell3(ta_x33, ta_sm36);
    float ta_cell43 = ta_cell3(ta_y34, ta_sm36);
    float ta_add44 = ta_perm0(ta_cell42) + ta_cell43;
    float ta_cell45 = ta_cell3(ta_z35, ta_sm36);
    float ta_add46 = ta_perm0(ta_add44) + ta_cell45;
    float ta_add47 = ta_perm0(ta_cell42 + 1.0) + ta_cell43;
    float ta_add48 = ta_perm0(ta_add47) + ta_cell45;
    float ta_sub49 = ta_sub40 - 1.0;
    float ta_add50 = ta_perm0(ta_add44 + 1.0) + ta_cell45;
    float ta_sub51 = ta_sub38 - 1.0;
    float ta_add52 = ta_perm0(ta_add47 + 1.0) + ta_cell45;
    float ta_sub53 = ta_sub37 - 1.0;
    float ta_lerp54 = ta_lerp2(ta_fade39, ta_lerp2(ta_fade41, ta_grad4(ta_perm0(ta_add46 + 1.0), ta_sub40, ta_sub38, ta_sub53), ta_grad4(ta_perm0(ta_add48 + 1.0), ta_sub49, ta_sub38, ta_sub53)), ta_lerp2(ta_fade41, ta_grad4(ta_perm0(ta_add50 + 1.0), ta_sub40, ta_sub51, ta_sub53), ta_grad4(ta_perm0(ta_add52 + 1.0), ta_sub49, ta_sub51, ta_sub53)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub37), ta_lerp2(ta_fade39, ta_lerp2(ta_fade41, ta_grad4(ta_perm0(ta_add46), ta_sub40, ta_sub38, ta_sub37), ta_grad4(ta_perm0(ta_add48), ta_sub49, ta_sub38, ta_sub37)), ta_lerp2(ta_fade41, ta_grad4(ta_perm0(ta_add50), ta_sub40, ta_sub51, ta_sub37), ta_grad4(ta_perm0(ta_add52), ta_sub49, ta_sub51, ta_sub37))), ta_lerp54);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float ta_sin6(float ta_x56)
{
    float ta_floor57 = floor(ta_x56 * 0.6366197466850281 + 0.5);
    float ta_sub58 = ta_floor57 - 4.0 * floor(ta_floor57 * 0.25);
    float ta_sub59 = ta_x56 - ta_floor57 * 1.5703125 - ta_floor57 * 0.0004837512969970703 - ta_floor57 * 7.549790126404332e-08;
    float ta_mul60 = ta_sub59 * ta_sub59;
    float ta_add61 = ta_sub59 + ta_sub59 * ta_mul60 * (ta_mul60 * (ta_mul60 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float ta_add62 = 1.0 - ta_mul60 * 0.5 + ta_mul60 * ta_mul60 * (ta_mul60 * (ta_mul60 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub58 < 0.5 ? ta_add61 : (ta_sub58 < 1.5 ? ta_add62 : (ta_sub58 < 2.5 ? -ta_add61 : -ta_add62));
}

float ta_value(
    point ta_P,
    float ntime)
{
    point ta_vadd67 = ta_P + ta_P * (sqrt(ta_P[0] * ta_P[0] + ta_P[1] * ta_P[1] + ta_P[2] * ta_P[2]) < 0.5 ? 2.0 : 1.0) * ntime;
    point ta_vadd68 = ta_vadd67 * 1.2 + point(0.0, 0.0, 0.37);
    point ta_vscale69 = ta_vadd68 * 2.0;
    point ta_vscale70 = ta_vadd68 * 4.0;
    float ta_add71 = abs(ta_snoise5(ta_vadd68[0], ta_vadd68[1], ta_vadd68[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale69[0], ta_vscale69[1], ta_vscale69[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale70[0], ta_vscale70[1], ta_vscale70[2], 2.0));
    point ta_vscale72 = ta_vadd68 * 8.0;
    float ta_v64 = 0.5 + 0.5 * ta_sin6(min(max(5.0 * (ta_vadd67[0] * 1.0 + ta_vadd67[1] * 0.3 + ta_vadd67[2] * 0.0 + 0.5 * (ta_add71 + 0.125 * abs(ta_snoise5(ta_vscale72[0], ta_vscale72[1], ta_vscale72[2], 3.0)))), (-1e+15)), 1e+15));
    return ta_v64;
}

color ta_color(
    point ta_P,
    float ntime)
{
    point ta_vadd74 = ta_P + ta_P * (sqrt(ta_P[0] * ta_P[0] + ta_P[1] * ta_P[1] + ta_P[2] * ta_P[2]) < 0.5 ? 2.0 : 1.0) * ntime;
    point ta_vadd75 = ta_vadd74 * 1.2 + point(0.0, 0.0, 0.37);
    point ta_vscale76 = ta_vadd75 * 2.0;
    point ta_vscale77 = ta_vadd75 * 4.0;
    float ta_add78 = abs(ta_snoise5(ta_vadd75[0], ta_vadd75[1], ta_vadd75[2], 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale76[0], ta_vscale76[1], ta_vscale76[2], 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale77[0], ta_vscale77[1], ta_vscale77[2], 2.0));
    point ta_vscale79 = ta_vadd75 * 8.0;
    float ta_add80 = 0.5 + 0.5 * ta_sin6(min(max(5.0 * (ta_vadd74[0] * 1.0 + ta_vadd74[1] * 0.3 + ta_vadd74[2] * 0.0 + 0.5 * (ta_add78 + 0.125 * abs(ta_snoise5(ta_vscale79[0], ta_vscale79[1], ta_vscale79[2], 3.0)))), (-1e+15)), 1e+15));
    float ta_mul81 = 3.0 * min(max(ta_add80, 0.0), 1.0);
    float ta_min82 = min(floor(ta_mul81), 2.0);
    point ta_vsellt83 = ta_min82 < 1.0 ? point(0.05, 0.05, 0.12) : (ta_min82 < 2.0 ? point(0.05, 0.05, 0.12) : point(0.3, 0.35, 0.6));
    point ta_vscale84 = ta_vsellt83 * (-0.5);
    point ta_vsellt85 = ta_min82 < 1.0 ? point(0.05, 0.05, 0.12) : (ta_min82 < 2.0 ? point(0.3, 0.35, 0.6) : point(0.85, 0.85, 0.8));
    point ta_vsellt86 = ta_min82 < 1.0 ? point(0.3, 0.35, 0.6) : (ta_min82 < 2.0 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4));
    point ta_vsellt87 = ta_min82 < 1.0 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4);
    float ta_sub88 = ta_mul81 - ta_min82;
    point ta_vscale89 = ((ta_vscale84 + ta_vsellt85 * 1.5 + ta_vsellt86 * (-1.5) + ta_vsellt87 * 0.5) * ta_sub88 + (ta_vsellt83 + ta_vsellt85 * (-2.5) + ta_vsellt86 * 2.0 + ta_vsellt87 * (-0.5))) * ta_sub88;
    point ta_rgb65 = (ta_vscale89 + (ta_vscale84 + ta_vsellt86 * 0.5)) * ta_sub88 + ta_vsellt85;
    color ta_c66 = color(ta_rgb65[0], ta_rgb65[1], ta_rgb65[2]);
    return ta_c66;
}

