/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v16)
{
    highp float ta_imod17 = ta_v16 - 289.0 * floor((ta_v16 + 0.5) / 289.0);
    highp float ta_mul18 = (34.0 * ta_imod17 + 10.0) * ta_imod17;
    return ta_mul18 - 289.0 * floor((ta_mul18 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t20)
{
    return ta_t20 * ta_t20 * ta_t20 * (ta_t20 * (ta_t20 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t22, highp float ta_a23, highp float ta_b24)
{
    return ta_a23 + ta_t22 * (ta_b24 - ta_a23);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v26, highp float ta_sm27)
{
    highp float ta_add28 = floor(ta_v26) + ta_sm27;
    highp float ta_sub29 = ta_add28 - 289.0 * floor(ta_add28 * 0.0034602076124567475);
    highp float ta_sellt30 = ta_sub29 < 0.0 ? ta_sub29 + 289.0 : ta_sub29;
    return ta_sellt30 < 288.5 ? ta_sellt30 : ta_sellt30 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h32, highp float ta_x33, highp float ta_y34, highp float ta_z35)
{
    highp float ta_imod36 = ta_h32 - 16.0 * floor((ta_h32 + 0.5) / 16.0);
    highp float ta_imod37 = ta_imod36 - 2.0 * floor((ta_imod36 + 0.5) / 2.0);
    highp float ta_sellt38 = ta_imod36 < 7.5 ? ta_x33 : ta_y34;
    highp float ta_floor39 = floor(ta_imod36 * 0.5);
    highp float ta_sellt40 = ta_imod36 < 3.5 ? ta_y34 : (ta_imod36 < 11.5 ? ta_z35 : (ta_imod37 < 0.5 ? ta_x33 : ta_z35));
    return (ta_imod37 < 0.5 ? ta_sellt38 : -ta_sellt38) + (ta_floor39 - 2.0 * floor((ta_floor39 + 0.5) / 2.0) < 0.5 ? ta_sellt40 : -ta_sellt40);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x42, highp float ta_y43, highp float ta_z44, highp float ta_sm45)
{
    highp float ta_sub46 = ta_z44 - floor(ta_z44);
    highp float ta_sub47 = ta_y43 - floor(ta_y43);
    highp float ta_fade48 = ta_fade1(ta_sub47);
    highp float ta_sub49 = ta_x42 - floor(ta_x42);
    highp float ta_fade50 = ta_fade1(ta_sub49);
    highp float ta_cell51 = ta_cell3(ta_x42, ta_sm45);
    highp float ta_cell52 = ta_cell3(ta_y43, ta_sm45);
    highp float ta_add53 = ta_perm0(ta_cell51) + ta_cell52;
    highp float ta_cell54 = ta_cell3(ta_z44, ta_sm45);
    highp float ta_add55 = ta_perm0(ta_add53) + ta_cell54;
    highp float ta_add56 = ta_perm0(ta_cell51 + 1.0) + ta_cell52;
    highp float ta_add57 = ta_perm0(ta_add56) + ta_cell54;
    highp float ta_sub58 = ta_sub49 - 1.0;
    highp float ta_add59 = ta_perm0(ta_add53 + 1.0) + ta_cell54;
    highp float ta_sub60 = ta_sub47 - 1.0;
    highp float ta_add61 = ta_perm0(ta_add56 + 1.0) + ta_cell54;
    highp float ta_sub62 = ta_sub46 - 1.0;
    highp float ta_lerp63 = ta_lerp2(ta_fade48, ta_lerp2(ta_fade50, ta_grad4(ta_perm0(ta_add55 + 1.0), ta_sub49, ta_sub47, ta_sub62), ta_grad4(ta_perm0(ta_add57 + 1.0), ta_sub58, ta_sub47, ta_sub62)), ta_lerp2(ta_fade50, ta_grad4(ta_perm0(ta_add59 + 1.0), ta_sub49, ta_sub60, ta_sub62), ta_grad4(ta_perm0(ta_add61 + 1.0), ta_sub58, ta_sub60, ta_sub62)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub46), ta_lerp2(ta_fade48, ta_lerp2(ta_fade50, ta_grad4(ta_perm0(ta_add55), ta_sub49, ta_sub47, ta_sub46), ta_grad4(ta_perm0(ta_add57), ta_sub58, ta_sub47, ta_sub46)), ta_lerp2(ta_fade50, ta_grad4(ta_perm0(ta_add59), ta_sub49, ta_sub60, ta_sub46), ta_grad4(ta_perm0(ta_add61), ta_sub58, ta_sub60, ta_sub46))), ta_lerp63);
}

/* sin(x): x less k pi/2 in three parts (k the nearest integer to x 2/pi), then the sine or cosine polynomial by k mod 4 */
highp float ta_sin6(highp float ta_x65)
{
    highp float ta_floor66 = floor(ta_x65 * 0.6366197466850281 + 0.5);
    highp float ta_sub67 = ta_floor66 - 4.0 * floor(ta_floor66 * 0.25);
    highp float ta_sub68 = ta_x65 - ta_floor66 * 1.5703125 - ta_floor66 * 0.0004837512969970703 - ta_floor66 * 7.549790126404332e-08;
    highp float ta_mul69 = ta_sub68 * ta_sub68;
    highp float ta_add70 = ta_sub68 + ta_sub68 * ta_mul69 * (ta_mul69 * (ta_mul69 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add71 = 1.0 - ta_mul69 * 0.5 + ta_mul69 * ta_mul69 * (ta_mul69 * (ta_mul69 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub67 < 0.5 ? ta_add70 : (ta_sub67 < 1.5 ? ta_add71 : (ta_sub67 < 2.5 ? -ta_add70 : -ta_add71));
}

/* cos(x) as sin(x) one quadrant on */
highp float ta_cos7(highp float ta_x73)
{
    highp float ta_floor74 = floor(ta_x73 * 0.6366197466850281 + 0.5);
    highp float ta_add75 = ta_floor74 + 1.0;
    highp float ta_sub76 = ta_add75 - 4.0 * floor(ta_add75 * 0.25);
    highp float ta_sub77 = ta_x73 - ta_floor74 * 1.5703125 - ta_floor74 * 0.0004837512969970703 - ta_floor74 * 7.549790126404332e-08;
    highp float ta_mul78 = ta_sub77 * ta_sub77;
    highp float ta_add79 = ta_sub77 + ta_sub77 * ta_mul78 * (ta_mul78 * (ta_mul78 * (-0.00019515295571181923) + 0.008332161232829094) + (-0.16666655242443085));
    highp float ta_add80 = 1.0 - ta_mul78 * 0.5 + ta_mul78 * ta_mul78 * (ta_mul78 * (ta_mul78 * 2.44331567955669e-05 + (-0.0013887316454201937)) + 0.04166664555668831);
    return ta_sub76 < 0.5 ? ta_add79 : (ta_sub76 < 1.5 ? ta_add80 : (ta_sub76 < 2.5 ? -ta_add79 : -ta_add80));
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_mul82 = 6.283185307179586 * ntime;
    highp vec3 ta_vadd83 = ta_P + ((vec3(1.0, 0.0, 0.0) * ta_cos7(ta_mul82) + vec3(0.0, 0.0, 1.0) * ta_sin6(ta_mul82) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 ta_vscale84 = ta_vadd83 * 2.0;
    highp vec3 ta_vscale85 = ta_vscale84 * 2.0;
    highp vec3 ta_vscale86 = ta_vscale84 * 4.0;
    highp float ta_add87 = abs(ta_snoise5(ta_vscale84.x, ta_vscale84.y, ta_vscale84.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale85.x, ta_vscale85.y, ta_vscale85.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale86.x, ta_vscale86.y, ta_vscale86.z, 2.0));
    highp vec3 ta_vadd88 = (ta_vadd83 + vec3(ta_add87, ta_add87, ta_add87) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 ta_vscale89 = ta_vadd88 * 2.0;
    highp vec3 ta_vscale90 = ta_vadd88 * 4.0;
    highp float ta_add91 = abs(ta_snoise5(ta_vadd88.x, ta_vadd88.y, ta_vadd88.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale89.x, ta_vscale89.y, ta_vscale89.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale90.x, ta_vscale90.y, ta_vscale90.z, 2.0));
    highp vec3 ta_vscale92 = ta_vadd88 * 8.0;
    highp vec3 ta_vscale93 = ta_vadd88 * 16.0;
    highp float ta_mul94 = 0.9 * (ta_add91 + 0.125 * abs(ta_snoise5(ta_vscale92.x, ta_vscale92.y, ta_vscale92.z, 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale93.x, ta_vscale93.y, ta_vscale93.z, 4.0)));
    highp float ta_mul95 = 3.0 * min(max(ta_mul94 < 0.15 ? 0.0 : (ta_mul94 >= 1.1 ? 1.0 : (ta_mul94 - 0.15) / (1.1 - 0.15) * ((ta_mul94 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((ta_mul94 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float ta_min96 = min(floor(ta_mul95), 2.0);
    highp vec3 ta_vsellt97 = ta_min96 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min96 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 ta_vscale98 = ta_vsellt97 * (-0.5);
    highp vec3 ta_vsellt99 = ta_min96 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min96 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 ta_vsellt100 = ta_min96 < 1.0 ? vec3(0.25, 0.25, 0.28) : (ta_min96 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 ta_vsellt101 = ta_min96 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float ta_sub102 = ta_mul95 - ta_min96;
    highp vec3 ta_vscale103 = ((ta_vscale98 + ta_vsellt99 * 1.5 + ta_vsellt100 * (-1.5) + ta_vsellt101 * 0.5) * ta_sub102 + (ta_vsellt97 + ta_vsellt99 * (-2.5) + ta_vsellt100 * 2.0 + ta_vsellt101 * (-0.5))) * ta_sub102;
    highp vec3 ta_rgb9 = (ta_vscale103 + (ta_vscale98 + ta_vsellt100 * 0.5)) * ta_sub102 + ta_vsellt99;
    return ta_rgb9;
}

highp float ta_srgb15(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame11 = floor(iTime * 24.0);
    highp float ntime = min(max(ta_frame11, 0.0), 3.0) / 3.0;
    highp float ta_scale12 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px13 = (fragCoord - 0.5 * (iResolution.xy - ta_scale12 * vec2(64.0, 64.0))) / ta_scale12;
    bool ta_inside14 = ta_px13.x >= 0.0 && ta_px13.y >= 0.0 && ta_px13.x <= 64.0 && ta_px13.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w107 = vec3((-1.0) + ta_px13.x * 0.03125, (-1.0) + ta_px13.y * 0.03125, 0.0);
    highp vec3 ta_P105 = vec3(ta_w107.x, ta_w107.y, 0.0);
    highp vec3 ta_c106 = ta_color(ta_P105, ntime);
    highp vec3 ta_out10;
    ta_out10 = ta_c106;
    if (!ta_inside14)
        ta_out10 = vec3(0.0);
    fragColor = vec4(ta_srgb15(ta_out10.x), ta_srgb15(ta_out10.y), ta_srgb15(ta_out10.z), 1.0);
}
