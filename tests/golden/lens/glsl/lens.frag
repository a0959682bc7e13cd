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
    highp vec3 ta_vadd67 = ta_P + ta_P * (sqrt(ta_P.x * ta_P.x + ta_P.y * ta_P.y + ta_P.z * ta_P.z) < 0.5 ? 2.0 : 1.0) * ntime;
    highp vec3 ta_vadd68 = ta_vadd67 * 1.2 + vec3(0.0, 0.0, 0.37);
    highp vec3 ta_vscale69 = ta_vadd68 * 2.0;
    highp vec3 ta_vscale70 = ta_vadd68 * 4.0;
    highp float ta_add71 = abs(ta_snoise5(ta_vadd68.x, ta_vadd68.y, ta_vadd68.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale69.x, ta_vscale69.y, ta_vscale69.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale70.x, ta_vscale70.y, ta_vscale70.z, 2.0));
    highp vec3 ta_vscale72 = ta_vadd68 * 8.0;
    highp float ta_add73 = 0.5 + 0.5 * ta_sin6(min(max(5.0 * (ta_vadd67.x * vec3(1.0, 0.3, 0.0).x + ta_vadd67.y * vec3(1.0, 0.3, 0.0).y + ta_vadd67.z * vec3(1.0, 0.3, 0.0).z + 0.5 * (ta_add71 + 0.125 * abs(ta_snoise5(ta_vscale72.x, ta_vscale72.y, ta_vscale72.z, 3.0)))), (-1e+15)), 1e+15));
    highp float ta_mul74 = 3.0 * min(max(ta_add73, 0.0), 1.0);
    highp float ta_min75 = min(floor(ta_mul74), 2.0);
    highp vec3 ta_vsellt76 = ta_min75 < 1.0 ? vec3(0.05, 0.05, 0.12) : (ta_min75 < 2.0 ? vec3(0.05, 0.05, 0.12) : vec3(0.3, 0.35, 0.6));
    highp vec3 ta_vscale77 = ta_vsellt76 * (-0.5);
    highp vec3 ta_vsellt78 = ta_min75 < 1.0 ? vec3(0.05, 0.05, 0.12) : (ta_min75 < 2.0 ? vec3(0.3, 0.35, 0.6) : vec3(0.85, 0.85, 0.8));
    highp vec3 ta_vsellt79 = ta_min75 < 1.0 ? vec3(0.3, 0.35, 0.6) : (ta_min75 < 2.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4));
    highp vec3 ta_vsellt80 = ta_min75 < 1.0 ? vec3(0.85, 0.85, 0.8) : vec3(0.95, 0.75, 0.4);
    highp float ta_sub81 = ta_mul74 - ta_min75;
    highp vec3 ta_vscale82 = ((ta_vscale77 + ta_vsellt78 * 1.5 + ta_vsellt79 * (-1.5) + ta_vsellt80 * 0.5) * ta_sub81 + (ta_vsellt76 + ta_vsellt78 * (-2.5) + ta_vsellt79 * 2.0 + ta_vsellt80 * (-0.5))) * ta_sub81;
    highp vec3 ta_rgb8 = (ta_vscale82 + (ta_vscale77 + ta_vsellt79 * 0.5)) * ta_sub81 + ta_vsellt78;
    return ta_rgb8;
}

void main()
{
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w86 = vec3((-1.0) + gl_FragCoord.x * 0.03125, (-1.0) + gl_FragCoord.y * 0.03125, 0.0);
    highp vec3 ta_P84 = vec3(ta_w86.x, ta_w86.y, 0.0);
    highp vec3 ta_c85 = ta_color(ta_P84, ntime);
    highp vec3 ta_out9;
    ta_out9 = ta_c85;
    ta_frag = vec4(ta_out9, 1.0);
}
