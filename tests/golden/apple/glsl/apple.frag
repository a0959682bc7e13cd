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
highp float ta_perm0(highp float ta_v10)
{
    highp float ta_imod11 = ta_v10 - 289.0 * floor((ta_v10 + 0.5) / 289.0);
    highp float ta_mul12 = (34.0 * ta_imod11 + 10.0) * ta_imod11;
    return ta_mul12 - 289.0 * floor((ta_mul12 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t14)
{
    return ta_t14 * ta_t14 * ta_t14 * (ta_t14 * (ta_t14 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t16, highp float ta_a17, highp float ta_b18)
{
    return ta_a17 + ta_t16 * (ta_b18 - ta_a17);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v20, highp float ta_sm21)
{
    highp float ta_add22 = floor(ta_v20) + ta_sm21;
    highp float ta_sub23 = ta_add22 - 289.0 * floor(ta_add22 * 0.0034602076124567475);
    highp float ta_sellt24 = ta_sub23 < 0.0 ? ta_sub23 + 289.0 : ta_sub23;
    return ta_sellt24 < 288.5 ? ta_sellt24 : ta_sellt24 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h26, highp float ta_x27, highp float ta_y28, highp float ta_z29)
{
    highp float ta_imod30 = ta_h26 - 16.0 * floor((ta_h26 + 0.5) / 16.0);
    highp float ta_imod31 = ta_imod30 - 2.0 * floor((ta_imod30 + 0.5) / 2.0);
    highp float ta_sellt32 = ta_imod30 < 7.5 ? ta_x27 : ta_y28;
    highp float ta_floor33 = floor(ta_imod30 * 0.5);
    highp float ta_sellt34 = ta_imod30 < 3.5 ? ta_y28 : (ta_imod30 < 11.5 ? ta_z29 : (ta_imod31 < 0.5 ? ta_x27 : ta_z29));
    return (ta_imod31 < 0.5 ? ta_sellt32 : -ta_sellt32) + (ta_floor33 - 2.0 * floor((ta_floor33 + 0.5) / 2.0) < 0.5 ? ta_sellt34 : -ta_sellt34);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x36, highp float ta_y37, highp float ta_z38, highp float ta_sm39)
{
    highp float ta_sub40 = ta_z38 - floor(ta_z38);
    highp float ta_sub41 = ta_y37 - floor(ta_y37);
    highp float ta_fade42 = ta_fade1(ta_sub41);
    highp float ta_sub43 = ta_x36 - floor(ta_x36);
    highp float ta_fade44 = ta_fade1(ta_sub43);
    highp float ta_cell45 = ta_cell3(ta_x36, ta_sm39);
    highp float ta_cell46 = ta_cell3(ta_y37, ta_sm39);
    highp float ta_add47 = ta_perm0(ta_cell45) + ta_cell46;
    highp float ta_cell48 = ta_cell3(ta_z38, ta_sm39);
    highp float ta_add49 = ta_perm0(ta_add47) + ta_cell48;
    highp float ta_add50 = ta_perm0(ta_cell45 + 1.0) + ta_cell46;
    highp float ta_add51 = ta_perm0(ta_add50) + ta_cell48;
    highp float ta_sub52 = ta_sub43 - 1.0;
    highp float ta_add53 = ta_perm0(ta_add47 + 1.0) + ta_cell48;
    highp float ta_sub54 = ta_sub41 - 1.0;
    highp float ta_add55 = ta_perm0(ta_add50 + 1.0) + ta_cell48;
    highp float ta_sub56 = ta_sub40 - 1.0;
    highp float ta_lerp57 = ta_lerp2(ta_fade42, ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add49 + 1.0), ta_sub43, ta_sub41, ta_sub56), ta_grad4(ta_perm0(ta_add51 + 1.0), ta_sub52, ta_sub41, ta_sub56)), ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add53 + 1.0), ta_sub43, ta_sub54, ta_sub56), ta_grad4(ta_perm0(ta_add55 + 1.0), ta_sub52, ta_sub54, ta_sub56)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub40), ta_lerp2(ta_fade42, ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add49), ta_sub43, ta_sub41, ta_sub40), ta_grad4(ta_perm0(ta_add51), ta_sub52, ta_sub41, ta_sub40)), ta_lerp2(ta_fade44, ta_grad4(ta_perm0(ta_add53), ta_sub43, ta_sub54, ta_sub40), ta_grad4(ta_perm0(ta_add55), ta_sub52, ta_sub54, ta_sub40))), ta_lerp57);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x59)
{
    highp float ta_floor60 = floor(ta_x59 * 0.6366197466850281 + 0.5);
    highp float ta_sub61 = ta_floor60 - 4.0 * floor(ta_floor60 * 0.25);
    highp float ta_sub62 = ta_x59 - ta_floor60 * 1.5703125 - ta_floor60 * 0.0004837512969970703 - ta_floor60 * 7.549790126404332e-08;
    highp float ta_mul63 = ta_sub62 * ta_sub62;
    highp float ta_add64 = ta_sub62 + ta_sub62 * ta_mul63 * (ta_mul63 * (ta_mul63 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add65 = 1.0 - ta_mul63 * 0.5 + ta_mul63 * ta_mul63 * (ta_mul63 * (ta_mul63 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub61 < 0.5 ? ta_add64 : (ta_sub61 < 1.5 ? ta_add65 : (ta_sub61 < 2.5 ? -ta_add64 : -ta_add65));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp vec3 ta_vadd67 = ta_P * 2.5 + vec3(0.5, 0.2, 0.37);
    highp vec3 ta_vscale68 = ta_vadd67 * 2.0;
    highp vec3 ta_vscale69 = ta_vadd67 * 4.0;
    highp float ta_add70 = ta_snoise5(ta_vadd67.x, ta_vadd67.y, ta_vadd67.z, 0.0) + 0.5 * ta_snoise5(ta_vscale68.x, ta_vscale68.y, ta_vscale68.z, 1.0) + 0.25 * ta_snoise5(ta_vscale69.x, ta_vscale69.y, ta_vscale69.z, 2.0);
    highp vec3 ta_vscale71 = ta_vadd67 * 8.0;
    highp vec3 ta_vscale72 = ta_vadd67 * 16.0;
    highp vec3 ta_vadd73 = ta_P * 3.0 + vec3(0.0, 0.0, 0.11);
    highp vec3 ta_vscale74 = ta_vadd73 * 2.0;
    highp vec3 ta_vscale75 = ta_vadd73 * 4.0;
    highp float ta_add76 = abs(ta_snoise5(ta_vadd73.x, ta_vadd73.y, ta_vadd73.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale75.x, ta_vscale75.y, ta_vscale75.z, 2.0));
    highp vec3 ta_vscale77 = ta_vadd73 * 8.0;
    highp float ta_add78 = 0.5 + 0.5 * ta_sin6(min(max(14.0 * (ta_P.x * vec3(0.0, 1.0, 0.0).x + ta_P.y * vec3(0.0, 1.0, 0.0).y + ta_P.z * vec3(0.0, 1.0, 0.0).z + 0.3 * (ta_add76 + 0.125 * abs(ta_snoise5(ta_vscale77.x, ta_vscale77.y, ta_vscale77.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_add79 = 0.5 + 0.6 * (ta_add70 + 0.125 * ta_snoise5(ta_vscale71.x, ta_vscale71.y, ta_vscale71.z, 3.0) + 0.0625 * ta_snoise5(ta_vscale72.x, ta_vscale72.y, ta_vscale72.z, 4.0)) + 0.3 * ta_add78;
    highp float ta_mul80 = 3.0 * min(max(0.77 * ta_add79, 0.0), 1.0);
    highp float ta_min81 = min(floor(ta_mul80), 2.0);
    highp float ta_mul82 = min(max(ntime, 0.0), 1.0) * 2.0;
    highp float ta_clamp83 = min(max(floor(ta_mul82), 0.0), 1.0);
    highp float ta_sub84 = ta_mul82 - ta_clamp83;
    highp vec3 ta_vmix85 = vec3(ta_clamp83 < 0.5 ? 0.3 : 0.75, ta_clamp83 < 0.5 ? 0.55 : 0.65, ta_clamp83 < 0.5 ? 0.1 : 0.1) * (1.0 - ta_sub84) + vec3(ta_clamp83 < 0.5 ? 0.75 : 0.6, ta_clamp83 < 0.5 ? 0.65 : 0.05, ta_clamp83 < 0.5 ? 0.1 : 0.03) * ta_sub84;
    highp vec3 ta_vmix86 = vec3(ta_clamp83 < 0.5 ? 0.45 : 0.85, ta_clamp83 < 0.5 ? 0.7 : 0.75, ta_clamp83 < 0.5 ? 0.15 : 0.2) * (1.0 - ta_sub84) + vec3(ta_clamp83 < 0.5 ? 0.85 : 0.8, ta_clamp83 < 0.5 ? 0.75 : 0.15, ta_clamp83 < 0.5 ? 0.2 : 0.05) * ta_sub84;
    highp vec3 ta_vsellt87 = ta_min81 < 1.0 ? vec3(ta_clamp83 < 0.5 ? 0.15 : 0.5, ta_clamp83 < 0.5 ? 0.35 : 0.45, ta_clamp83 < 0.5 ? 0.05 : 0.05) * (1.0 - ta_sub84) + vec3(ta_clamp83 < 0.5 ? 0.5 : 0.35, ta_clamp83 < 0.5 ? 0.45 : 0.02, ta_clamp83 < 0.5 ? 0.05 : 0.02) * ta_sub84 : (ta_min81 < 2.0 ? ta_vmix85 : ta_vmix86);
    highp vec3 ta_vscale88 = (ta_vsellt87 * (-1.0) + (ta_min81 < 1.0 ? ta_vmix85 : (ta_min81 < 2.0 ? ta_vmix86 : vec3(ta_clamp83 < 0.5 ? 0.6 : 0.9, ta_clamp83 < 0.5 ? 0.8 : 0.85, ta_clamp83 < 0.5 ? 0.3 : 0.4) * (1.0 - ta_sub84) + vec3(ta_clamp83 < 0.5 ? 0.9 : 0.9, ta_clamp83 < 0.5 ? 0.85 : 0.45, ta_clamp83 < 0.5 ? 0.4 : 0.2) * ta_sub84))) * (ta_mul80 - ta_min81);
    highp vec3 ta_rgb8 = ta_vscale88 + ta_vsellt87;
    return ta_rgb8;
}

void main()
{
    /* The reference camera: perspective, eye (0, 0, 4), fov 35, onto the sphere of radius 1.
     * W is the window coordinate; along (sx, sy, -1), with q = sx^2 + sy^2,
     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant r^2 - q (D^2 - r^2)
     * (a miss where negative); the eye is outside: the nearer root
     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / (D + sqrt). */
    highp vec3 ta_w92 = vec3(gl_FragCoord.x * 0.03125 - 1.0, (gl_FragCoord.y * 0.03125 - 1.0) * 1.0, 0.0);
    highp float ta_sx93 = ta_w92.x * 0.3152987888789835;
    highp float ta_sy94 = ta_w92.y * 0.3152987888789835;
    highp float ta_q95 = ta_sx93 * ta_sx93 + ta_sy94 * ta_sy94;
    highp float ta_disc96 = 1.0 - ta_q95 * 15.0;
    highp float ta_sq97 = sqrt(max(ta_disc96, 0.0));
    highp float ta_s98 = 15.0 / (4.0 + ta_sq97);
    highp vec3 ta_P90 = vec3(ta_s98 * ta_sx93, ta_s98 * ta_sy94, (4.0 * ta_sq97 + 1.0) / (4.0 + ta_sq97));
    highp float ta_hit99 = ta_disc96 < 0.0 ? 0.0 : 1.0;
    highp float ta_nx100 = ta_P90.x / 1.0;
    highp float ta_ny101 = ta_P90.y / 1.0;
    highp float ta_nz102 = ta_P90.z / 1.0;
    highp vec3 ta_c91 = ta_color(ta_P90, ntime);
    highp vec3 ta_out9;
    if (ta_hit99 > 0.5) {
        /* Lambert: ambient + (1 - ambient) max(0, N . L) */
        ta_out9 = (ta_c91 * (0.2 + 0.8 * max(0.0, ta_nx100 * (-0.48507125007266594) + ta_ny101 * 0.48507125007266594 + ta_nz102 * 0.7276068751089989)));
    } else {
        ta_out9 = vec3(0.0, 0.0, 0.0);
    }
    ta_frag = vec4(ta_out9, 1.0);
}
