// Shared by every frame of the set: room, lights, robots. Coordinates: POV-Ray's (y up); a world
// point (x, y, z up) is <x, z, y>. Pigments are linear albedos (assumed_gamma 1).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#default { finish { ambient 0.12 diffuse 0.75 } }
light_source { <1.5, 2.4, 1.0> rgb 0.55 }
light_source { <-2.2, 2.4, -1.3> rgb 0.40 }
plane { y, 0 pigment { checker rgb 0.10, rgb 0.55 scale 0.5 translate <0, 0.1, 0> } finish { specular 0.15 roughness 0.02 } }
plane { y, 2.600000 pigment { rgb 0.6 } }
plane { x, -4.000000 pigment { rgb 0.45 } }
plane { -x, -4.000000 pigment { rgb 0.45 } }
plane { z, -3.000000 pigment { rgb 0.45 } }
plane { -z, -3.000000 pigment { rgb 0.45 } }
box { <1.0, 0, 2.99>, <1.9, 2.05, 3.0> pigment { rgb 0.95 } finish { ambient 0.3 diffuse 0.75 } }
box { <-3.99, 0, -1.5>, <-4.0, 2.05, -0.6> pigment { rgb 0.95 } finish { ambient 0.3 diffuse 0.75 } }
box { <3.99, 0, 0.4>, <4.0, 2.05, 1.3> pigment { rgb 0.95 } finish { ambient 0.3 diffuse 0.75 } }
box { <-2.5, 0, -2.99>, <-1.6, 2.05, -3.0> pigment { rgb 0.95 } finish { ambient 0.3 diffuse 0.75 } }
box { <-1.55, 0.95, 2.97>, <-0.25, 1.95, 3.0> pigment { rgb 0.05 } }
box { <-1.5, 1.0, 2.96>, <-0.3, 1.9, 2.97> pigment { granite turbulence 0.4 color_map { [0 rgb 0.05] [0.3 rgb 0.7] [0.5 rgb 0.25] [0.7 rgb 0.9] [1 rgb 0.15] } scale 0.5 } }
box { <3.97, 0.35, -2.05>, <4.0, 1.05, -0.85> pigment { rgb 0.05 } }
box { <3.96, 0.4, -2.0>, <3.97, 1.0, -0.9> pigment { marble turbulence 1.2 color_map { [0 rgb 0.9] [0.4 rgb 0.2] [0.7 rgb 0.6] [1 rgb 0.95] } scale 0.3 } }
box { <-3.97, 0.5, 0.8>, <-4.0, 1.6, 2.2> pigment { rgb 0.05 } }
box { <-3.96, 0.55, 0.85>, <-3.97, 1.55, 2.15> pigment { wrinkles color_map { [0 rgb 0.1] [0.5 rgb 0.8] [1 rgb 0.3] } scale 0.15 } }
box { <0.5, 0.2, -2.96>, <2.5, 1.2, -2.97> pigment { granite turbulence 0.4 color_map { [0 rgb 0.05] [0.3 rgb 0.7] [0.5 rgb 0.25] [0.7 rgb 0.9] [1 rgb 0.15] } scale 0.5 } rotate <0, 0, 0> }
box { <-4, 0, -3>, <4, 0.08, -2.985> pigment { rgb 0.9 } }
box { <-4, 0, 2.985>, <4, 0.08, 3> pigment { rgb 0.9 } }
#declare Robot_Body = union {
  box { <-0.25, 0.040000000000000001, -0.14999999999999999>, <0.14999999999999999, 0.23999999999999999, 0.14999999999999999> pigment { rgb 0.05 } finish { specular 0.3 roughness 0.03 } }
  cylinder { <0, 0.080000000000000002, 0.155>, <0, 0.080000000000000002, 0.19>, 0.080000 pigment { rgb 0.03 } }
  cylinder { <0, 0.080000000000000002, -0.155>, <0, 0.080000000000000002, -0.19>, 0.080000 pigment { rgb 0.03 } }
  sphere { <-0.20000000000000001, 0.025000000000000001, 0>, 0.025 pigment { rgb 0.2 } }
}
#declare Robot = union {
  object { Robot_Body }
  cylinder { <0, 0.23999999999999999, 0>, <0, 0.40000000000000002, 0>, 0.008 pigment { rgb 0.3 } finish { specular 0.5 roughness 0.01 } }
  sphere { <0, 0.45000000000000001, 0>, 0.050000 pigment { rgb 0.85 } }
}
