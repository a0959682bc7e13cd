/* texanim OSL include apple (exact mode: the reference noise): generated, do not edit.
 * #include it in a shader, then call
 *   float apple_value(point P, float ntime, ...)  the texture value
 *   color apple_color(point P, float ntime, ...)  its linear colour
 * with ntime the normalised time in [0,1] and P in the texture's space
 * (e.g. transform("object", P)); the exposed parameters follow ntime. Every
 * name starts with apple_. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
float apple_perm0(float apple_v7)
{
    float apple_imod8 = apple_v7 - 289.0 * floor((apple_v7 + 0.5) / 289.0);
    float apple_mul9 = (34.0 * apple_imod8 + 10.0) * apple_imod8;
    return apple_mul9 - 289.0 * floor((apple_mul9 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
float apple_fade1(float apple_t11)
{
    return apple_t11 * apple_t11 * apple_t11 * (apple_t11 * (apple_t11 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
float apple_lerp2(float apple_t13, float apple_a14, float apple_b15)
{
    return apple_a14 + apple_t13 * (apple_b15 - apple_a14);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
float apple_cell3(float apple_v17, float apple_sm18)
{
    float apple_add19 = floor(apple_v17) + apple_sm18;
    float apple_sub20 = apple_add19 - 289.0 * floor(apple_add19 * 0.0034602076124567475);
    float apple_sellt21 = apple_sub20 < 0.0 ? apple_sub20 + 289.0 : apple_sub20;
    return apple_sellt21 < 288.5 ? apple_sellt21 : apple_sellt21 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
float apple_grad4(float apple_h23, float apple_x24, float apple_y25, float apple_z26)
{
    float apple_imod27 = apple_h23 - 16.0 * floor((apple_h23 + 0.5) / 16.0);
    float apple_imod28 = apple_imod27 - 2.0 * floor((apple_imod27 + 0.5) / 2.0);
    float apple_sellt29 = apple_imod27 < 7.5 ? apple_x24 : apple_y25;
    float apple_floor30 = floor(apple_imod27 * 0.5);
    float apple_sellt31 = apple_imod27 < 3.5 ? apple_y25 : (apple_imod27 < 11.5 ? apple_z26 : (apple_imod28 < 0.5 ? apple_x24 : apple_z26));
    return (apple_imod28 < 0.5 ? apple_sellt29 : -apple_sellt29) + (apple_floor30 - 2.0 * floor((apple_floor30 + 0.5) / 2.0) < 0.5 ? apple_sellt31 : -apple_sellt31);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
float apple_snoise5(float apple_x33, float apple_y34, float apple_z35, float apple_sm36)
{
    float apple_sub37 = apple_z35 - floor(apple_z35);
    float apple_sub38 = apple_y34 - floor(apple_y34);
    float apple_fade39 = apple_fade1(apple_sub38);
    float apple_sub40 = apple_x33 - floor(apple_x33);
    float apple_fade41 = apple_fade1(apple_sub40);
    float apple_cell42 = apple_cell3(apple_x33, apple_sm36);
    float apple_cell43 = apple_cell3(apple_y34, apple_sm36);
    float apple_add44 = apple_perm0(apple_cell42) + apple_cell43;
    float apple_cell45 = apple_cell3(apple_z35, apple_sm36);
    float apple_add46 = apple_perm0(apple_add44) + apple_cell45;
    float apple_add47 = apple_perm0(apple_cell42 + 1.0) + apple_cell43;
    float apple_add48 = apple_perm0(apple_add47) + apple_cell45;
    float apple_sub49 = apple_sub40 - 1.0;
    float apple_add50 = apple_perm0(apple_add44 + 1.0) + apple_cell45;
    float apple_sub51 = apple_sub38 - 1.0;
    float apple_add52 = apple_perm0(apple_add47 + 1.0) + apple_cell45;
    float apple_sub53 = apple_sub37 - 1.0;
    float apple_lerp54 = apple_lerp2(apple_fade39, apple_lerp2(apple_fade41, apple_grad4(apple_perm0(apple_add46 + 1.0), apple_sub40, apple_sub38, apple_sub53), apple_grad4(apple_perm0(apple_add48 + 1.0), apple_sub49, apple_sub38, apple_sub53)), apple_lerp2(apple_fade41, apple_grad4(apple_perm0(apple_add50 + 1.0), apple_sub40, apple_sub51, apple_sub53), apple_grad4(apple_perm0(apple_add52 + 1.0), apple_sub49, apple_sub51, apple_sub53)));
    return 0.96 * apple_lerp2(apple_fade1(apple_sub37), apple_lerp2(apple_fade39, apple_lerp2(apple_fade41, apple_grad4(apple_perm0(apple_add46), apple_sub40, apple_sub38, apple_sub37), apple_grad4(apple_perm0(apple_add48), apple_sub49, apple_sub38, apple_sub37)), apple_lerp2(apple_fade41, apple_grad4(apple_perm0(apple_add50), apple_sub40, apple_sub51, apple_sub37), apple_grad4(apple_perm0(apple_add52), apple_sub49, apple_sub51, apple_sub37))), apple_lerp54);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
float apple_sin6(float apple_x56)
{
    float apple_floor57 = floor(apple_x56 * 0.6366197466850281 + 0.5);
    float apple_sub58 = apple_floor57 - 4.0 * floor(apple_floor57 * 0.25);
    float apple_sub59 = apple_x56 - apple_floor57 * 1.5703125 - apple_floor57 * 0.0004837512969970703 - apple_floor57 * 7.549790126404332e-08;
    float apple_mul60 = apple_sub59 * apple_sub59;
    float apple_add61 = apple_sub59 + apple_sub59 * apple_mul60 * (apple_mul60 * (apple_mul60 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    float apple_add62 = 1.0 - apple_mul60 * 0.5 + apple_mul60 * apple_mul60 * (apple_mul60 * (apple_mul60 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return apple_sub58 < 0.5 ? apple_add61 : (apple_sub58 < 1.5 ? apple_add62 : (apple_sub58 < 2.5 ? -apple_add61 : -apple_add62));
}

float apple_value(
    point apple_P,
    float ntime)
{
    point apple_vadd67 = apple_P * 2.5 + point(0.5, 0.2, 0.37);
    point apple_vscale68 = apple_vadd67 * 2.0;
    point apple_vscale69 = apple_vadd67 * 4.0;
    float apple_add70 = apple_snoise5(apple_vadd67[0], apple_vadd67[1], apple_vadd67[2], 0.0) + 0.5 * apple_snoise5(apple_vscale68[0], apple_vscale68[1], apple_vscale68[2], 1.0) + 0.25 * apple_snoise5(apple_vscale69[0], apple_vscale69[1], apple_vscale69[2], 2.0);
    point apple_vscale71 = apple_vadd67 * 8.0;
    point apple_vscale72 = apple_vadd67 * 16.0;
    point apple_vadd73 = apple_P * 3.0 + point(0.0, 0.0, 0.11);
    point apple_vscale74 = apple_vadd73 * 2.0;
    point apple_vscale75 = apple_vadd73 * 4.0;
    float apple_add76 = abs(apple_snoise5(apple_vadd73[0], apple_vadd73[1], apple_vadd73[2], 0.0)) + 0.5 * abs(apple_snoise5(apple_vscale74[0], apple_vscale74[1], apple_vscale74[2], 1.0)) + 0.25 * abs(apple_snoise5(apple_vscale75[0], apple_vscale75[1], apple_vscale75[2], 2.0));
    point apple_vscale77 = apple_vadd73 * 8.0;
    float apple_add78 = 0.5 + 0.5 * apple_sin6(min(max(14.0 * (apple_P[0] * 0.0 + apple_P[1] * 1.0 + apple_P[2] * 0.0 + 0.3 * (apple_add76 + 0.125 * abs(apple_snoise5(apple_vscale77[0], apple_vscale77[1], apple_vscale77[2], 3.0)))), (-1e+15)), 1e+15));
    float apple_add79 = 0.5 + 0.6 * (apple_add70 + 0.125 * apple_snoise5(apple_vscale71[0], apple_vscale71[1], apple_vscale71[2], 3.0) + 0.0625 * apple_snoise5(apple_vscale72[0], apple_vscale72[1], apple_vscale72[2], 4.0)) + 0.3 * apple_add78;
    float apple_v64 = 0.77 * apple_add79;
    return apple_v64;
}

color apple_color(
    point apple_P,
    float ntime)
{
    point apple_vadd81 = apple_P * 2.5 + point(0.5, 0.2, 0.37);
    point apple_vscale82 = apple_vadd81 * 2.0;
    point apple_vscale83 = apple_vadd81 * 4.0;
    float apple_add84 = apple_snoise5(apple_vadd81[0], apple_vadd81[1], apple_vadd81[2], 0.0) + 0.5 * apple_snoise5(apple_vscale82[0], apple_vscale82[1], apple_vscale82[2], 1.0) + 0.25 * apple_snoise5(apple_vscale83[0], apple_vscale83[1], apple_vscale83[2], 2.0);
    point apple_vscale85 = apple_vadd81 * 8.0;
    point apple_vscale86 = apple_vadd81 * 16.0;
    point apple_vadd87 = apple_P * 3.0 + point(0.0, 0.0, 0.11);
    point apple_vscale88 = apple_vadd87 * 2.0;
    point apple_vscale89 = apple_vadd87 * 4.0;
    float apple_add90 = abs(apple_snoise5(apple_vadd87[0], apple_vadd87[1], apple_vadd87[2], 0.0)) + 0.5 * abs(apple_snoise5(apple_vscale88[0], apple_vscale88[1], apple_vscale88[2], 1.0)) + 0.25 * abs(apple_snoise5(apple_vscale89[0], apple_vscale89[1], apple_vscale89[2], 2.0));
    point apple_vscale91 = apple_vadd87 * 8.0;
    float apple_add92 = 0.5 + 0.5 * apple_sin6(min(max(14.0 * (apple_P[0] * 0.0 + apple_P[1] * 1.0 + apple_P[2] * 0.0 + 0.3 * (apple_add90 + 0.125 * abs(apple_snoise5(apple_vscale91[0], apple_vscale91[1], apple_vscale91[2], 3.0)))), (-1e+15)), 1e+15));
    float apple_add93 = 0.5 + 0.6 * (apple_add84 + 0.125 * apple_snoise5(apple_vscale85[0], apple_vscale85[1], apple_vscale85[2], 3.0) + 0.0625 * apple_snoise5(apple_vscale86[0], apple_vscale86[1], apple_vscale86[2], 4.0)) + 0.3 * apple_add92;
    float apple_mul94 = 3.0 * min(max(0.77 * apple_add93, 0.0), 1.0);
    float apple_min95 = min(floor(apple_mul94), 2.0);
    float apple_mul96 = min(max(ntime, 0.0), 1.0) * 2.0;
    float apple_clamp97 = min(max(floor(apple_mul96), 0.0), 1.0);
    float apple_sub98 = apple_mul96 - apple_clamp97;
    point apple_vmix99 = point(apple_clamp97 < 0.5 ? 0.3 : 0.75, apple_clamp97 < 0.5 ? 0.55 : 0.65, apple_clamp97 < 0.5 ? 0.1 : 0.1) * (1 - apple_sub98) + point(apple_clamp97 < 0.5 ? 0.75 : 0.6, apple_clamp97 < 0.5 ? 0.65 : 0.05, apple_clamp97 < 0.5 ? 0.1 : 0.03) * apple_sub98;
    point apple_vmix100 = point(apple_clamp97 < 0.5 ? 0.45 : 0.85, apple_clamp97 < 0.5 ? 0.7 : 0.75, apple_clamp97 < 0.5 ? 0.15 : 0.2) * (1 - apple_sub98) + point(apple_clamp97 < 0.5 ? 0.85 : 0.8, apple_clamp97 < 0.5 ? 0.75 : 0.15, apple_clamp97 < 0.5 ? 0.2 : 0.05) * apple_sub98;
    point apple_vsellt101 = apple_min95 < 1.0 ? point(apple_clamp97 < 0.5 ? 0.15 : 0.5, apple_clamp97 < 0.5 ? 0.35 : 0.45, apple_clamp97 < 0.5 ? 0.05 : 0.05) * (1 - apple_sub98) + point(apple_clamp97 < 0.5 ? 0.5 : 0.35, apple_clamp97 < 0.5 ? 0.45 : 0.02, apple_clamp97 < 0.5 ? 0.05 : 0.02) * apple_sub98 : (apple_min95 < 2.0 ? apple_vmix99 : apple_vmix100);
    point apple_vscale102 = (apple_vsellt101 * (-1.0) + (apple_min95 < 1.0 ? apple_vmix99 : (apple_min95 < 2.0 ? apple_vmix100 : point(apple_clamp97 < 0.5 ? 0.6 : 0.9, apple_clamp97 < 0.5 ? 0.8 : 0.85, apple_clamp97 < 0.5 ? 0.3 : 0.4) * (1 - apple_sub98) + point(apple_clamp97 < 0.5 ? 0.9 : 0.9, apple_clamp97 < 0.5 ? 0.85 : 0.45, apple_clamp97 < 0.5 ? 0.4 : 0.2) * apple_sub98))) * (apple_mul94 - apple_min95);
    point apple_rgb65 = apple_vscale102 + apple_vsellt101;
    color apple_c66 = color(apple_rgb65[0], apple_rgb65[1], apple_rgb65[2]);
    return apple_c66;
}

