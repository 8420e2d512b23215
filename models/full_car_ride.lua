-- models/full_car_ride.lua: the thesis car with what a ride model of a
-- hump crossing needs (14 DOF).
--
-- Everything is full_car_8dof (Al-Hindi 2009, Appendix B: masses,
-- inertias, suspension and tyre stiffnesses, suspension damping, the
-- geometry, the driver's seat spring and damper), with these additions:
--
--   * tyre radial damping C_t on each tyre, beside its stiffness;
--   * one-sided tyres: a tyre pushes but never pulls (contact(): it
--     leaves the road when its total compression, static preload plus
--     dynamic, reaches zero; its damper stops with it);
--   * bump and rebound stops on each suspension (clearance laws: a stop
--     engages after gap_bump of compression or gap_reb of extension from
--     the static equilibrium);
--   * fore-aft motion: the body's surge x_G (held by a soft driveline
--     spring and damper, the vehicle keeping its speed), each wheel's own
--     fore-aft coordinate x_XX on a longitudinal compliance K_x, C_x to its
--     body point, which sits h_w below the centre of mass (the wheel
--     centre), so fore-aft forces pitch the body;
--   * the longitudinal tyre force of the effective road plane (Pacejka,
--     Tire and Vehicle Dynamics, ch. 10; Schmeitz 2004): the vertical tyre
--     force times the effective slope of the road under the tyre,
--     backwards, at the wheel centre (longitudinal{}; lambda_x scales it,
--     0 switches it off).  With --input tandem the slope is the tandem
--     cams' (src/tandem.c); with the rigid envelope it is the envelope's
--     slope, the direction of a rigid disc's contact force;
--   * the driver's seat h_D above the centre of mass with a fore-aft seat
--     coordinate x_D (as models/full_car_seat_xz.lua), and a one-sided
--     cushion: the seat spring and damper push the occupant up but cannot
--     hold them down, so the occupant leaves the cushion when the seat
--     would pull (contact() on the seat's compression, its static preload
--     the occupant's weight).
--
-- Options when another model includes this one (the refinement study,
-- studies/ride/): tyres = "two-sided" (linear tyres, as the thesis),
-- seat = "two-sided" (a seat that can pull the occupant down).  The stops
-- switch off with --set K_bump=0 --set K_reb=0 and the longitudinal force
-- with --set lambda_x=0.
--
-- Outputs: a_driver (the seat mass, z), a_driver_x (its fore-aft
-- acceleration, role driver_x: the multi-axis ISO 2631-1 evaluation),
-- a_floor (the body under the seat, z, role floor: the SEAT value), a_body
-- (the centre of mass, z), F_tyre_FR .. F_tyre_RL (each tyre's total
-- vertical force, static plus dynamic, spring plus damper, N, compression
-- positive), F_long_FR .. F_long_RL (the longitudinal tyre forces, N,
-- positive backwards), F_seat (the cushion's force on the occupant),
-- d_susp_XX (the suspension travels, compression positive).
--
-- Values not from the thesis (each an assumption, with its reasoning):
--   h_w    0.25 m: a wheel centre at the loaded radius 0.30 m of the
--          thesis's R_T2 class of tyre below a centre of mass 0.55 m above
--          the road (a typical saloon's; the thesis gives no height);
--   K_x    3.5e5 N/m: a fore-aft wheel mode near 15 Hz for the 40 kg wheel
--          (the order of the longitudinal stiffness 358 kN/m of the
--          MF-Tyre example file tyres/205_60R15.tir); C_x 750 N s/m, about
--          10 % of critical;
--   C_t    50 N s/m: the VERTICAL_DAMPING of that example file;
--   stops  gap_bump 0.05 m, gap_reb 0.08 m, K_bump = K_reb = 100 kN/m, as
--          models/full_car_arb_stops.lua;
--   h_D, K_Dx, C_Dx as models/full_car_seat_xz.lua (0.5 m; a 2.5 Hz
--          fore-aft seat mode with 30 % damping);
--   K_Gx   1150 N/m, C_Gx 1835 N s/m: the driveline holding the body's
--          speed, a 0.2 Hz mode critically damped (below the ride band;
--          without it the surge has no stiffness, and the static
--          equilibrium of the one-sided tyres needs one).
local opts = ... or {}

local base = include("full_car_8dof", { surge = "x_G", remove = { "FR", "FL", "RR", "RL", "D" } })
local car, p = base.car, base.p

model { name = "full_car_ride", title = "thesis car with tyre damping, one-sided tyres and seat, stops, fore-aft motion and longitudinal tyre forces (14 DOF)",
        source = "full_car_8dof (Appendix B); the additions' values in the file's header" }

local q = params {
  { "h_w",      0.25,  "m",     "wheel centres below the centre of mass (assumed)" },
  { "K_x",      3.5e5, "N/m",   "wheel fore-aft stiffness to the body (assumed: 15 Hz for the wheel mass)" },
  { "C_x",      750,   "N*s/m", "wheel fore-aft damping (assumed: 10 % of critical)" },
  { "C_t",      50,    "N*s/m", "tyre radial damping (MF-Tyre example file VERTICAL_DAMPING)" },
  { "lambda_x", 1,     "1",     "longitudinal tyre force scale (1: the effective road plane's; 0: none)" },
  { "gap_bump", 0.05,  "m",     "suspension compression before the bump stop (assumed)" },
  { "gap_reb",  0.08,  "m",     "suspension extension before the rebound stop (assumed)" },
  { "K_bump",   100e3, "N/m",   "bump stop stiffness (assumed; 0: no stop)" },
  { "K_reb",    100e3, "N/m",   "rebound stop stiffness (assumed; 0: no stop)" },
  { "h_D",      0.5,   "m",     "driver seat attachment, above the centre of mass (assumed)" },
  { "K_Dx",     18.5e3, "N/m",  "driver seat fore-aft stiffness (assumed: 2.5 Hz with m_D)" },
  { "C_Dx",     707,   "N*s/m", "driver seat fore-aft damping (assumed: 30 % of critical)" },
  { "K_Gx",     1150,  "N/m",   "body surge to the driveline (assumed: 0.2 Hz)" },
  { "C_Gx",     1835,  "N*s/m", "body surge damping (assumed: critical)" },
}

local tyre_law = opts.tyres == "two-sided" and linear() or contact()
local seat_law = opts.seat == "two-sided" and linear() or contact()
local ks = bilinear { beta = p.beta_k, threshold = p.zs_k }
local cs = bilinear { beta = p.beta_c, threshold = p.zs_c }

local corners = {
  { "FR", p.e, -p.a, p.m_FR, p.K_FR, p.C_FR, p.K_F1 }, { "FL", p.e, p.b, p.m_FL, p.K_FL, p.C_FL, p.K_F2 },
  { "RR", -p.d, -p.a, p.m_RR, p.K_RR, p.C_RR, p.K_R1 }, { "RL", -p.d, p.b, p.m_RL, p.K_RL, p.C_RL, p.K_R2 },
}
for _, c in ipairs(corners) do
  local n = c[1]
  wheel { n, on = car, x = c[2], y = c[3], z = -q.h_w, m = c[4], k = c[5], c = c[6], kt = c[7], ct = q.C_t,
          kx = q.K_x, cx = q.C_x, law = ks, damper_law = cs, tyre_law = tyre_law, longitudinal = q.lambda_x }
  spring { "stops_" .. n, n, "z_" .. n, k = q.K_bump,
           law = { clearance { gap = q.gap_bump }, clearance { gap = q.gap_reb, side = "extension", k = q.K_reb } } }
  output { "F_tyre_" .. n, load = { "tyre_" .. n, "tyre_damp_" .. n } }
  output { "F_long_" .. n, force = "fx_" .. n }
  output { "d_susp_" .. n, deflection = "susp_" .. n }
end

-- the driver's seat, h_D above the centre of mass, fore-aft and vertical
car:point("D", p.r_x, p.r_y, q.h_D)
mass { "z_D", x = "x_D", z = "z_D", m = p.m_D }
-- (the occupant on top of the cushion: its compression is positive when
-- the occupant sinks into it, so the contact law's preload is the weight)
spring { "seat_D", "z_D", "D", k = p.K_D, law = seat_law }
damper { "seat_damp_D", "z_D", "D", c = p.C_D, law = seat_law }
spring { "seat_x_D", "D", "z_D", k = q.K_Dx, along = "x" }
damper { "seat_damp_x_D", "D", "z_D", c = q.C_Dx, along = "x" }

-- the driveline holding the speed
car:point("CG", 0, 0, 0)
spring { "drive_x", "ground", "CG", k = q.K_Gx, along = "x" }
damper { "drive_damp_x", "ground", "CG", c = q.C_Gx, along = "x" }

output { "a_driver", accel = "z_D" }
output { "a_driver_x", accel = "x_D", role = "driver_x" }
output { "a_floor", accel = "D", axis = "z", role = "floor" }
output { "F_seat", load = { "seat_D", "seat_damp_D" } }

dof_order { "z_FR", "z_FL", "z_RR", "z_RL", "z_D", "z_G", "theta_x", "theta_y",
            "x_G", "x_FR", "x_FL", "x_RR", "x_RL", "x_D" }

return { car = car, p = p, q = q }
