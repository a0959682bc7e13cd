/* texanim Shadertoy form ta (exact mode: the reference noise): generated, do not edit.
 * Paste into Shadertoy's Image tab as it is. The scene's 64 x 64 view is
 * fitted to iResolution; frame i of 4 shows from iTime = i / 24 s, the last
 * one held after the end.
 * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */

/* one hash stage: ((34 v + 10) v) mod 289 for an integer v */
highp float ta_perm0(highp float ta_v14)
{
    highp float ta_imod15 = ta_v14 - 289.0 * floor((ta_v14 + 0.5) / 289.0);
    highp float ta_mul16 = (34.0 * ta_imod15 + 10.0) * ta_imod15;
    return ta_mul16 - 289.0 * floor((ta_mul16 + 0.5) / 289.0);
}

/* the quintic fade t^3 (t (6 t - 15) + 10) */
highp float ta_fade1(highp float ta_t18)
{
    return ta_t18 * ta_t18 * ta_t18 * (ta_t18 * (ta_t18 * 6.0 - 15.0) + 10.0);
}

/* a + t (b - a) */
highp float ta_lerp2(highp float ta_t20, highp float ta_a21, highp float ta_b22)
{
    return ta_a21 + ta_t20 * (ta_b22 - ta_a21);
}

/* the lattice cell of v plus the reduced seed sm, mod 289 */
highp float ta_cell3(highp float ta_v24, highp float ta_sm25)
{
    highp float ta_add26 = floor(ta_v24) + ta_sm25;
    highp float ta_sub27 = ta_add26 - 289.0 * floor(ta_add26 * 0.0034602076124567475);
    highp float ta_sellt28 = ta_sub27 < 0.0 ? ta_sub27 + 289.0 : ta_sub27;
    return ta_sellt28 < 288.5 ? ta_sellt28 : ta_sellt28 - 289.0;
}

/* Perlin's improved-noise gradient h mod 16 dotted with (x, y, z) */
highp float ta_grad4(highp float ta_h30, highp float ta_x31, highp float ta_y32, highp float ta_z33)
{
    highp float ta_imod34 = ta_h30 - 16.0 * floor((ta_h30 + 0.5) / 16.0);
    highp float ta_imod35 = ta_imod34 - 2.0 * floor((ta_imod34 + 0.5) / 2.0);
    highp float ta_sellt36 = ta_imod34 < 7.5 ? ta_x31 : ta_y32;
    highp float ta_floor37 = floor(ta_imod34 * 0.5);
    highp float ta_sellt38 = ta_imod34 < 3.5 ? ta_y32 : (ta_imod34 < 11.5 ? ta_z33 : (ta_imod35 < 0.5 ? ta_x31 : ta_z33));
    return (ta_imod35 < 0.5 ? ta_sellt36 : -ta_sellt36) + (ta_floor37 - 2.0 * floor((ta_floor37 + 0.5) / 2.0) < 0.5 ? ta_sellt38 : -ta_sellt38);
}

/* signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289 */
highp float ta_snoise5(highp float ta_x40, highp float ta_y41, highp float ta_z42, highp float ta_sm43)
{
    highp float ta_sub44 = ta_z42 - floor(ta_z42);
    highp float ta_sub45 = ta_y41 - floor(ta_y41);
    highp float ta_fade46 = ta_fade1(ta_sub45);
    highp float ta_sub47 = ta_x40 - floor(ta_x40);
    highp float ta_fade48 = ta_fade1(ta_sub47);
    highp float ta_cell49 = ta_cell3(ta_x40, ta_sm43);
    highp float ta_cell50 = ta_cell3(ta_y41, ta_sm43);
    highp float ta_add51 = ta_perm0(ta_cell49) + ta_cell50;
    highp float ta_cell52 = ta_cell3(ta_z42, ta_sm43);
    highp float ta_add53 = ta_perm0(ta_add51) + ta_cell52;
    highp float ta_add54 = ta_perm0(ta_cell49 + 1.0) + ta_cell50;
    highp float ta_add55 = ta_perm0(ta_add54) + ta_cell52;
    highp float ta_sub56 = ta_sub47 - 1.0;
    highp float ta_add57 = ta_perm0(ta_add51 + 1.0) + ta_cell52;
    highp float ta_sub58 = ta_sub45 - 1.0;
    highp float ta_add59 = ta_perm0(ta_add54 + 1.0) + ta_cell52;
    highp float ta_sub60 = ta_sub44 - 1.0;
    highp float ta_lerp61 = ta_lerp2(ta_fade46, ta_lerp2(ta_fade48, ta_grad4(ta_perm0(ta_add53 + 1.0), ta_sub47, ta_sub45, ta_sub60), ta_grad4(ta_perm0(ta_add55 + 1.0), ta_sub56, ta_sub45, ta_sub60)), ta_lerp2(ta_fade48, ta_grad4(ta_perm0(ta_add57 + 1.0), ta_sub47, ta_sub58, ta_sub60), ta_grad4(ta_perm0(ta_add59 + 1.0), ta_sub56, ta_sub58, ta_sub60)));
    return 0.96 * ta_lerp2(ta_fade1(ta_sub44), ta_lerp2(ta_fade46, ta_lerp2(ta_fade48, ta_grad4(ta_perm0(ta_add53), ta_sub47, ta_sub45, ta_sub44), ta_grad4(ta_perm0(ta_add55), ta_sub56, ta_sub45, ta_sub44)), ta_lerp2(ta_fade48, ta_grad4(ta_perm0(ta_add57), ta_sub47, ta_sub58, ta_sub44), ta_grad4(ta_perm0(ta_add59), ta_sub56, ta_sub58, ta_sub44))), ta_lerp61);
}

highp vec3 ta_color(highp vec3 ta_P, highp float ntime)
{
    highp float ta_mul63 = 6.283185307179586 * ntime;
    highp vec3 ta_vadd64 = ta_P + ((vec3(1.0, 0.0, 0.0) * cos(ta_mul63) + vec3(0.0, 0.0, 1.0) * sin(ta_mul63) - vec3(1.0, 0.0, 0.0)) * 0.15 + vec3(0.0, (-1.0), 0.0) * (1.2 * ntime));
    highp vec3 ta_vscale65 = ta_vadd64 * 2.0;
    highp vec3 ta_vscale66 = ta_vscale65 * 2.0;
    highp vec3 ta_vscale67 = ta_vscale65 * 4.0;
    highp float ta_add68 = abs(ta_snoise5(ta_vscale65.x, ta_vscale65.y, ta_vscale65.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale66.x, ta_vscale66.y, ta_vscale66.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale67.x, ta_vscale67.y, ta_vscale67.z, 2.0));
    highp vec3 ta_vadd69 = (ta_vadd64 + vec3(ta_add68, ta_add68, ta_add68) * 0.12) * 2.5 + vec3(0.1, 0.2, 0.37);
    highp vec3 ta_vscale70 = ta_vadd69 * 2.0;
    highp vec3 ta_vscale71 = ta_vadd69 * 4.0;
    highp float ta_add72 = abs(ta_snoise5(ta_vadd69.x, ta_vadd69.y, ta_vadd69.z, 0.0)) + 0.5 * abs(ta_snoise5(ta_vscale70.x, ta_vscale70.y, ta_vscale70.z, 1.0)) + 0.25 * abs(ta_snoise5(ta_vscale71.x, ta_vscale71.y, ta_vscale71.z, 2.0));
    highp vec3 ta_vscale73 = ta_vadd69 * 8.0;
    highp vec3 ta_vscale74 = ta_vadd69 * 16.0;
    highp float ta_mul75 = 0.9 * (ta_add72 + 0.125 * abs(ta_snoise5(ta_vscale73.x, ta_vscale73.y, ta_vscale73.z, 3.0)) + 0.0625 * abs(ta_snoise5(ta_vscale74.x, ta_vscale74.y, ta_vscale74.z, 4.0)));
    highp float ta_mul76 = 3.0 * min(max(ta_mul75 < 0.15 ? 0.0 : (ta_mul75 >= 1.1 ? 1.0 : (ta_mul75 - 0.15) / (1.1 - 0.15) * ((ta_mul75 - 0.15) / (1.1 - 0.15)) * (3.0 - 2.0 * ((ta_mul75 - 0.15) / (1.1 - 0.15)))), 0.0), 1.0);
    highp float ta_min77 = min(floor(ta_mul76), 2.0);
    highp vec3 ta_vsellt78 = ta_min77 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min77 < 2.0 ? vec3(0.02, 0.02, 0.03) : vec3(0.25, 0.25, 0.28));
    highp vec3 ta_vscale79 = ta_vsellt78 * (-0.5);
    highp vec3 ta_vsellt80 = ta_min77 < 1.0 ? vec3(0.02, 0.02, 0.03) : (ta_min77 < 2.0 ? vec3(0.25, 0.25, 0.28) : vec3(0.6, 0.6, 0.62));
    highp vec3 ta_vsellt81 = ta_min77 < 1.0 ? vec3(0.25, 0.25, 0.28) : (ta_min77 < 2.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95));
    highp vec3 ta_vsellt82 = ta_min77 < 1.0 ? vec3(0.6, 0.6, 0.62) : vec3(0.92, 0.92, 0.95);
    highp float ta_sub83 = ta_mul76 - ta_min77;
    highp vec3 ta_vscale84 = ((ta_vscale79 + ta_vsellt80 * 1.5 + ta_vsellt81 * (-1.5) + ta_vsellt82 * 0.5) * ta_sub83 + (ta_vsellt78 + ta_vsellt80 * (-2.5) + ta_vsellt81 * 2.0 + ta_vsellt82 * (-0.5))) * ta_sub83;
    highp vec3 ta_rgb7 = (ta_vscale84 + (ta_vscale79 + ta_vsellt81 * 0.5)) * ta_sub83 + ta_vsellt80;
    return ta_rgb7;
}

highp float ta_srgb13(highp float v)
{
    v = min(max(v, 0.0), 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    highp float ta_frame9 = floor(iTime * 24.0);
    highp float ntime = min(max(ta_frame9, 0.0), 3.0) / 3.0;
    highp float ta_scale10 = min(iResolution.x / 64.0, iResolution.y / 64.0);
    highp vec2 ta_px11 = (fragCoord - 0.5 * (iResolution.xy - ta_scale10 * vec2(64.0, 64.0))) / ta_scale10;
    bool ta_inside12 = ta_px11.x >= 0.0 && ta_px11.y >= 0.0 && ta_px11.x <= 64.0 && ta_px11.y <= 64.0;
    /* The reference camera: orthographic, down -z onto the plane z = 0;
     * the texture point is the pixel centre on the view window. */
    highp vec3 ta_w88 = vec3((-1.0) + ta_px11.x * 0.03125, (-1.0) + ta_px11.y * 0.03125, 0.0);
    highp vec3 ta_P86 = vec3(ta_w88.x, ta_w88.y, 0.0);
    highp vec3 ta_c87 = ta_color(ta_P86, ntime);
    highp vec3 ta_out8;
    ta_out8 = ta_c87;
    if (!ta_inside12)
        ta_out8 = vec3(0.0);
    fragColor = vec4(ta_srgb13(ta_out8.x), ta_srgb13(ta_out8.y), ta_srgb13(ta_out8.z), 1.0);
}
