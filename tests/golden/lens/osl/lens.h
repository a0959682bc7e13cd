/* texanim OSL include lens (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float lens_value(point P, float ntime, ...)  the texture value
 *   color lens_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with lens_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float lens_perm0(float lens_v7)
{
    float lens_imod8 = lens_v7 - 289.0 * floor((lens_v7 + 0.5) / 289.0);
    float lens_mul9 = (34.0 * lens_imod8 + 10.0) * lens_imod8;
    return lens_mul9 - 289.0 * floor((lens_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float lens_fade1(float lens_t11)
{
    return lens_t11 * lens_t11 * lens_t11 * (lens_t11 * (lens_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float lens_lerp2(float lens_t13, float lens_a14, float lens_b15)
{
    return lens_a14 + lens_t13 * (lens_b15 - lens_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float lens_cell3(float lens_v17, float lens_sm18)
{
    float lens_add19 = floor(lens_v17) + lens_sm18;
    float lens_sub20 = lens_add19 - 289.0 * floor(lens_add19 * 0.0034602076124567475);
    float lens_sellt21 = lens_sub20 < 0.0 ? lens_sub20 + 289.0 : lens_sub20;
    return lens_sellt21 < 288.5 ? lens_sellt21 : lens_sellt21 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float lens_grad4(float lens_h23, float lens_x24, float lens_y25, float lens_z26)
{
    float lens_imod27 = lens_h23 - 16.0 * floor((lens_h23 + 0.5) / 16.0);
    float lens_imod28 = lens_imod27 - 2.0 * floor((lens_imod27 + 0.5) / 2.0);
    float lens_sellt29 = lens_imod27 < 7.5 ? lens_x24 : lens_y25;
    float lens_floor30 = floor(lens_imod27 * 0.5);
    float lens_sellt31 = lens_imod27 < 3.5 ? lens_y25 : (lens_imod27 < 11.5 ? lens_z26 : (lens_imod28 < 0.5 ? lens_x24 : lens_z26));
    return (lens_imod28 < 0.5 ? lens_sellt29 : -lens_sellt29) + (lens_floor30 - 2.0 * floor((lens_floor30 + 0.5) / 2.0) < 0.5 ? lens_sellt31 : -lens_sellt31);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float lens_snoise5(float lens_x33, float lens_y34, float lens_z35, float lens_sm36)
{
    float lens_sub37 = lens_z35 - floor(lens_z35);
    float lens_sub38 = lens_y34 - floor(lens_y34);
    float lens_fade39 = lens_fade1(lens_sub38);
    float lens_sub40 = lens_x33 - floor(lens_x33);
    float lens_fade41 = lens_fade1(lens_sub40);
    float lens_cell42 = lens_cell3(lens_x33, lens_sm36);
    float lens_cell43 = lens_cell3(lens_y34, lens_sm36);
    float lens_add44 = lens_perm0(lens_cell42) + lens_cell43;
    float lens_cell45 = lens_cell3(lens_z35, lens_sm36);
    float lens_add46 = lens_perm0(lens_add44) + lens_cell45;
    float lens_add47 = lens_perm0(lens_cell42 + 1.0) + lens_cell43;
    float lens_add48 = lens_perm0(lens_add47) + lens_cell45;
    float lens_sub49 = lens_sub40 - 1.0;
    float lens_add50 = lens_perm0(lens_add44 + 1.0) + lens_cell45;
    float lens_sub51 = lens_sub38 - 1.0;
    float lens_add52 = lens_perm0(lens_add47 + 1.0) + lens_cell45;
    float lens_sub53 = lens_sub37 - 1.0;
    float lens_lerp54 = lens_lerp2(lens_fade39, lens_lerp2(lens_fade41, lens_grad4(lens_perm0(lens_add46 + 1.0), lens_sub40, lens_sub38, lens_sub53), lens_grad4(lens_perm0(lens_add48 + 1.0), lens_sub49, lens_sub38, lens_sub53)), lens_lerp2(lens_fade41, lens_grad4(lens_perm0(lens_add50 + 1.0), lens_sub40, lens_sub51, lens_sub53), lens_grad4(lens_perm0(lens_add52 + 1.0), lens_sub49, lens_sub51, lens_sub53)));
    return 0.96 * lens_lerp2(lens_fade1(lens_sub37), lens_lerp2(lens_fade39, lens_lerp2(lens_fade41, lens_grad4(lens_perm0(lens_add46), lens_sub40, lens_sub38, lens_sub37), lens_grad4(lens_perm0(lens_add48), lens_sub49, lens_sub38, lens_sub37)), lens_lerp2(lens_fade41, lens_grad4(lens_perm0(lens_add50), lens_sub40, lens_sub51, lens_sub37), lens_grad4(lens_perm0(lens_add52), lens_sub49, lens_sub51, lens_sub37))), lens_lerp54);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float lens_sin6(float lens_x56)
{
    float lens_floor57 = floor(lens_x56 * 0.6366197466850281 + 0.5);
    float lens_sub58 = lens_floor57 - 4.0 * floor(lens_floor57 * 0.25);
    float lens_sub59 = lens_x56 - lens_floor57 * 1.5703125 - lens_floor57 * 0.0004837512969970703 - lens_floor57 * 7.549790126404332e-08;
    float lens_mul60 = lens_sub59 * lens_sub59;
    float lens_add61 = lens_sub59 + lens_sub59 * lens_mul60 * (lens_mul60 * (lens_mul60 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float lens_add62 = 1.0 - lens_mul60 * 0.5 + lens_mul60 * lens_mul60 * (lens_mul60 * (lens_mul60 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return lens_sub58 < 0.5 ? lens_add61 : (lens_sub58 < 1.5 ? lens_add62 : (lens_sub58 < 2.5 ? -lens_add61 : -lens_add62));
}

float lens_value(
    point lens_P,
    float ntime)
{
    point lens_vadd67 = lens_P + lens_P * (sqrt(lens_P[0] * lens_P[0] + lens_P[1] * lens_P[1] + lens_P[2] * lens_P[2]) < 0.5 ? 2.0 : 1.0) * ntime;
    point lens_vadd68 = lens_vadd67 * 1.2 + point(0.0, 0.0, 0.37);
    point lens_vscale69 = lens_vadd68 * 2.0;
    point lens_vscale70 = lens_vadd68 * 4.0;
    float lens_add71 = abs(lens_snoise5(lens_vadd68[0], lens_vadd68[1], lens_vadd68[2], 0.0)) + 0.5 * abs(lens_snoise5(lens_vscale69[0], lens_vscale69[1], lens_vscale69[2], 1.0)) + 0.25 * abs(lens_snoise5(lens_vscale70[0], lens_vscale70[1], lens_vscale70[2], 2.0));
    point lens_vscale72 = lens_vadd68 * 8.0;
    float lens_v64 = 0.5 + 0.5 * lens_sin6(min(max(5.0 * (lens_vadd67[0] * 1.0 + lens_vadd67[1] * 0.3 + lens_vadd67[2] * 0.0 + 0.5 * (lens_add71 + 0.125 * abs(lens_snoise5(lens_vscale72[0], lens_vscale72[1], lens_vscale72[2], 3.0)))), (-1e+15)), 1e+15));
    return lens_v64;
}

color lens_color(
    point lens_P,
    float ntime)
{
    point lens_vadd74 = lens_P + lens_P * (sqrt(lens_P[0] * lens_P[0] + lens_P[1] * lens_P[1] + lens_P[2] * lens_P[2]) < 0.5 ? 2.0 : 1.0) * ntime;
    point lens_vadd75 = lens_vadd74 * 1.2 + point(0.0, 0.0, 0.37);
    point lens_vscale76 = lens_vadd75 * 2.0;
    point lens_vscale77 = lens_vadd75 * 4.0;
    float lens_add78 = abs(lens_snoise5(lens_vadd75[0], lens_vadd75[1], lens_vadd75[2], 0.0)) + 0.5 * abs(lens_snoise5(lens_vscale76[0], lens_vscale76[1], lens_vscale76[2], 1.0)) + 0.25 * abs(lens_snoise5(lens_vscale77[0], lens_vscale77[1], lens_vscale77[2], 2.0));
    point lens_vscale79 = lens_vadd75 * 8.0;
    float lens_add80 = 0.5 + 0.5 * lens_sin6(min(max(5.0 * (lens_vadd74[0] * 1.0 + lens_vadd74[1] * 0.3 + lens_vadd74[2] * 0.0 + 0.5 * (lens_add78 + 0.125 * abs(lens_snoise5(lens_vscale79[0], lens_vscale79[1], lens_vscale79[2], 3.0)))), (-1e+15)), 1e+15));
    float lens_mul81 = 3.0 * min(max(lens_add80, 0.0), 1.0);
    float lens_min82 = min(floor(lens_mul81), 2.0);
    point lens_vsellt83 = lens_min82 < 1.0 ? point(0.05, 0.05, 0.12) : (lens_min82 < 2.0 ? point(0.05, 0.05, 0.12) : point(0.3, 0.35, 0.6));
    point lens_vscale84 = lens_vsellt83 * (-0.5);
    point lens_vsellt85 = lens_min82 < 1.0 ? point(0.05, 0.05, 0.12) : (lens_min82 < 2.0 ? point(0.3, 0.35, 0.6) : point(0.85, 0.85, 0.8));
    point lens_vsellt86 = lens_min82 < 1.0 ? point(0.3, 0.35, 0.6) : (lens_min82 < 2.0 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4));
    point lens_vsellt87 = lens_min82 < 1.0 ? point(0.85, 0.85, 0.8) : point(0.95, 0.75, 0.4);
    float lens_sub88 = lens_mul81 - lens_min82;
    point lens_vscale89 = ((lens_vscale84 + lens_vsellt85 * 1.5 + lens_vsellt86 * (-1.5) + lens_vsellt87 * 0.5) * lens_sub88 + (lens_vsellt83 + lens_vsellt85 * (-2.5) + lens_vsellt86 * 2.0 + lens_vsellt87 * (-0.5))) * lens_sub88;
    point lens_rgb65 = (lens_vscale89 + (lens_vscale84 + lens_vsellt86 * 0.5)) * lens_sub88 + lens_vsellt85;
    color lens_c66 = color(lens_rgb65[0], lens_rgb65[1], lens_rgb65[2]);
    return lens_c66;
}

