// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
#ifndef (ntime) #declare ntime = 0; #end
// exact signed 3-D noise (lib/noise_tmpl.h): function(x, y, z, 289 + seed)
#declare ta_n71 = function(ta_a0, ta_a1, ta_a2) {
  (0.96*(ta_a1+(ta_a0*(ta_a2-ta_a1))))
}
#declare ta_n70 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n71(ta_a1,(ta_a2+(ta_a0*(ta_a3-ta_a2))),(ta_a4+(ta_a0*(ta_a5-ta_a4))))
}
#declare ta_n69 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n70(ta_a1,ta_a2,(ta_a3+(ta_a0*(ta_a4-ta_a3))),(ta_a5+(ta_a0*(ta_a6-ta_a5))),(ta_a7+(ta_a0*(ta_a8-ta_a7))),(ta_a9+(ta_a0*(ta_a10-ta_a9))))
}
#declare ta_n68 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n69((((ta_a0*ta_a0)*ta_a0)*((ta_a0*((ta_a0*6)-15))+10)),(((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),(((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a3-7),select((ta_a3-3),select((ta_a3-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a3-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a3-11),select((ta_a3-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a3-13),(ta_a0+ta_a1),((-ta_a1)+ta_a2),select((ta_a3-15),((-ta_a0)+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a4-7),select((ta_a4-3),select((ta_a4-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a4-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a4-11),select((ta_a4-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a4-13),((ta_a0-1)+ta_a1),((-ta_a1)+ta_a2),select((ta_a4-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a5-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a5-11),select((ta_a5-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a5-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a5-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a6-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a6-11),select((ta_a6-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a6-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a6-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a7-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a7-11),select((ta_a7-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a7-13),(ta_a0+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a7-15),((-ta_a0)+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a8-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a8-11),select((ta_a8-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a8-13),((ta_a0-1)+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a8-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a9-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a9-11),select((ta_a9-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a9-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a9-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a10-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a10-11),select((ta_a10-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a10-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a10-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))))
}
#declare ta_n67 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_n68(ta_a0,ta_a1,ta_a2,mod(mod((((34*ta_a3)+10)*ta_a3),289),16),mod(mod((((34*ta_a5)+10)*ta_a5),289),16),mod(mod((((34*ta_a4)+10)*ta_a4),289),16),mod(mod((((34*ta_a6)+10)*ta_a6),289),16),mod(mod((((34*ta_a3)+44)*(ta_a3+1)),289),16),mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),mod(mod((((34*ta_a4)+44)*(ta_a4+1)),289),16),mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16))
}
#declare ta_n66 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n67(ta_a0,ta_a1,ta_a2,(mod((((34*ta_a4)+10)*ta_a4),289)+ta_a3),(mod((((34*ta_a4)+44)*(ta_a4+1)),289)+ta_a3),(mod((((34*ta_a5)+10)*ta_a5),289)+ta_a3),(mod((((34*ta_a5)+44)*(ta_a5+1)),289)+ta_a3))
}
#declare ta_n65 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n66(ta_a0,ta_a1,ta_a2,ta_a5,(mod((((34*ta_a3)+10)*ta_a3),289)+ta_a4),(mod((((34*ta_a3)+44)*(ta_a3+1)),289)+ta_a4))
}
#declare ta_sn64 = function(ta_a0, ta_a1, ta_a2, ta_a3) {
  ta_n65((ta_a0-floor(ta_a0)),(ta_a1-floor(ta_a1)),(ta_a2-floor(ta_a2)),mod((floor(mod(ta_a0,289))+ta_a3),289),mod((floor(mod(ta_a1,289))+ta_a3),289),mod((floor(mod(ta_a2,289))+ta_a3),289))
}
#declare ta_u72 = max(ntime,0);
#declare ta_u73 = min(ta_u72,1);
#declare ta_u74 = pow(ta_u73,2);
#declare ta_u75 = ((-1.25)*ta_u74);
#declare ta_u76 = (2.5+ta_u75);
#declare ta_u77 = (0.5*ta_u76);
#declare ta_u78 = (0.2*ta_u73);
#declare ta_u79 = (0.5+ta_u78);
#declare ta_u80 = (0*ta_u79);
#declare ta_u81 = select((-7),ta_u79,ta_u80);
#declare ta_u82 = (ta_u79*ta_u79);
#declare ta_u83 = (0*ta_u82);
#declare ta_u84 = select((-6),ta_u82,ta_u83);
#declare ta_u85 = (ta_u82*ta_u79);
#declare ta_u86 = (0*ta_u85);
#declare ta_u87 = select((-5),ta_u85,ta_u86);
#declare ta_u88 = (ta_u85*ta_u79);
#declare ta_u89 = (0*ta_u88);
#declare ta_u90 = select((-4),ta_u88,ta_u89);
#declare ta_u91 = (ta_u88*ta_u79);
#declare ta_u92 = (0*ta_u91);
#declare ta_u93 = select((-3),ta_u91,ta_u92);
#declare ta_u94 = (ta_u91*ta_u79);
#declare ta_u95 = (0*ta_u94);
#declare ta_u96 = select((-2),ta_u94,ta_u95);
#declare ta_u97 = (ta_u94*ta_u79);
#declare ta_u98 = (0*ta_u97);
#declare ta_u99 = select((-1),ta_u97,ta_u98);
// fbm, seed 0
#declare ta_fb100 = function(ta_a0, ta_a1, ta_a2) {
  ((((((((ta_sn64(ta_a0,ta_a1,ta_a2,289))
  +(ta_u81*ta_sn64((ta_a0*2),(ta_a1*2),(ta_a2*2),290)))
  +(ta_u84*ta_sn64((ta_a0*4),(ta_a1*4),(ta_a2*4),291)))
  +(ta_u87*ta_sn64((ta_a0*8),(ta_a1*8),(ta_a2*8),292)))
  +(ta_u90*ta_sn64((ta_a0*16),(ta_a1*16),(ta_a2*16),293)))
  +(ta_u93*ta_sn64((ta_a0*32),(ta_a1*32),(ta_a2*32),294)))
  +(ta_u96*ta_sn64((ta_a0*64),(ta_a1*64),(ta_a2*64),295)))
  +(ta_u99*ta_sn64((ta_a0*128),(ta_a1*128),(ta_a2*128),296)))
}
// texture value
#declare ta_value = function(x, y, z) {
  (0.5+(ta_u77*ta_fb100(((x*1.5)+0.3),((y*1.5)+0.1),((z*1.5)+0.7))))
}
// colour channel
#declare ta_c103 = function(ta_a0, ta_a1) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),0.01,((0.01*ta_a1)+0.01)),select((ta_a0-3),((0.06*ta_a1)+0.02),((0.68*ta_a1)+0.08))),select((ta_a0-6),select((ta_a0-5),(((-0.61)*ta_a1)+0.76),(((-0.09999999999999999)*ta_a1)+0.15)),select((ta_a0-7),((0.35000000000000003*ta_a1)+0.05),((0.5499999999999999*ta_a1)+0.4))))
}
#declare ta_c102 = function(ta_a0, ta_a1) {
  ta_c103(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c101 = function(ta_a0) {
  ta_c102(ta_a0,
  min(floor(ta_a0),7))
}
#declare ta_r = function(x, y, z) {
  ta_c101((8*min(max((0.5+(ta_u77*ta_fb100(((x*1.5)+0.3),((y*1.5)+0.1),((z*1.5)+0.7)))),0),1)))
}
// colour channel
#declare ta_c106 = function(ta_a0, ta_a1) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),((0.039999999999999994*ta_a1)+0.02),((0.09*ta_a1)+0.06)),select((ta_a0-3),((0.19999999999999998*ta_a1)+0.15),((0.35*ta_a1)+0.35))),select((ta_a0-6),select((ta_a0-5),(((-0.24999999999999994)*ta_a1)+0.7),(((-0.16999999999999998)*ta_a1)+0.45)),select((ta_a0-7),((0.019999999999999962*ta_a1)+0.28),((0.6499999999999999*ta_a1)+0.3))))
}
#declare ta_c105 = function(ta_a0, ta_a1) {
  ta_c106(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c104 = function(ta_a0) {
  ta_c105(ta_a0,
  min(floor(ta_a0),7))
}
#declare ta_g = function(x, y, z) {
  ta_c104((8*min(max((0.5+(ta_u77*ta_fb100(((x*1.5)+0.3),((y*1.5)+0.1),((z*1.5)+0.7)))),0),1)))
}
// colour channel
#declare ta_c110 = function(ta_a0, ta_a1, ta_a2) {
  select((ta_a0-4),select((ta_a0-2),select((ta_a0-1),((0.15*ta_a1)+0.15),(ta_a2+0.3)),select((ta_a0-3),((0.14999999999999997*ta_a1)+0.45),(((-0.14999999999999997)*ta_a1)+0.6))),select((ta_a0-6),select((ta_a0-5),(((-0.35)*ta_a1)+0.45),(((-0.05)*ta_a1)+0.1)),select((ta_a0-7),(ta_a2+0.05),((0.75*ta_a1)+0.2))))
}
#declare ta_c109 = function(ta_a0, ta_a1) {
  ta_c110(ta_a0,
  ta_a1,
  (0.15000000000000002*ta_a1))
}
#declare ta_c108 = function(ta_a0, ta_a1) {
  ta_c109(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c107 = function(ta_a0) {
  ta_c108(ta_a0,
  min(floor(ta_a0),7))
}
#declare ta_b = function(x, y, z) {
  ta_c107((8*min(max((0.5+(ta_u77*ta_fb100(((x*1.5)+0.3),((y*1.5)+0.1),((z*1.5)+0.7)))),0),1)))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#declare ta_pigment = pigment {
  average
  pigment_map {
    [1 function { max(0, min(1, ta_r(x, y, z))) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ta_g(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ta_b(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
}
#declare ta_normal = normal { function { ta_value(x, y, z) } }
