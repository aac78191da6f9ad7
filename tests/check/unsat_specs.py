"""Small specs for the unsat-certificate tests (motion, discrete tasks, pairs)."""
from __future__ import annotations

CORRIDOR = """
spec corridor
workspace box(0, 0, 10, 6)
obstacle w1 box(3, 0, 4, 4)
obstacle w2 box(6, 2, 7, 6)
region exit box(8.5, 0.5, 9.5, 1.5)
robot R1 controllable {
  radius 0.25  accel -1.0 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0)
}
task go for R1 { action move { } }
problem reach for R1 using go {
  goal inside(exit)
  horizon 8
  require G (px' - px <= 3 & px - px' <= 3 & py' - py <= 4 & py - py' <= 4)
}
"""

CARRY = """
spec carry
workspace box(0, 0, 10, 5)
obstacle wall box(4, 0, 5, 3)
region A box(0.5, 0.5, 1.5, 1.5)
region B box(8, 0.5, 9, 1.5)
robot R1 controllable {
  radius 0.25  accel -1.0 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0)
}
set objects = {o1, o2}
set places = {A, B, held}
task t for R1 {
  var loc[o in objects] : places
  var n : 0..2
  var busy : bool
  var fuel : real
  action move { pre fuel >= 1  eff fuel' = fuel - 1 }
  action pick(o in objects) {
    pre inside(A) & loc[o] = A
    eff loc[o]' = held & busy' & stay & n' = n + 1
  }
  action drop(o in objects) {
    pre inside(B) & loc[o] = held
    eff loc[o]' = B & !busy' & stay
  }
}
problem p for R1 using t {
  init loc[o1] = A & loc[o2] = A & !busy & n = 0 & fuel = 3
  goal loc[o1] = B & loc[o2] = B
  horizon 8
  require G (px' - px <= 5 & px - px' <= 5 & py' - py <= 5 & py - py' <= 5)
  require F busy
}
"""

# a task whose every formula shape the encoder unrolls: U, R, W, F, G, X, <->, ->, !=, in
TEMPORAL = """
spec temporal
workspace box(0, 0, 4, 4)
robot R1 controllable {
  radius 0.25  accel -1.0 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0)
}
set modes = {a, b, c}
task t for R1 {
  var m : modes
  var k : 0..3
  var f : bool
  action step { pre k < 3  eff k' = k + 1 & (f' <-> !f) }
  action switch { pre m != c  eff m' in {b, c} & stay }
  action rest { eff stay }
}
problem p for R1 using t {
  init m = a & k = 0 & !f
  goal m = c & k >= 2 & f
  horizon 6
  require (k = 0) U (m = b)
  require G (px <= 3) & (f R (k <= 3)) & (m != c W k >= 1)
  require G (f -> X (k >= 1))
}
"""
