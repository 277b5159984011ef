// Courant spacing of a clustering node (paper section 3, step 2, with its formula corrected).
//
// For shallow-water waves the celerity is sqrt(g h), so a time step dt and an edge length dl
// give the Courant number C = sqrt(g h) dt / dl. Solving for the edge length:
//   dl = sqrt(g h) dt / C.
// The paper prints "dl = dt / (C sqrt(g h))", which has units of s^2/m and shrinks the spacing
// where the water is deep: a misprint (design.md). This function implements the correct form.
#pragma once

namespace tetfront {

// Target spacing (m) of a clustering node from its Courant parameters.
//   courant     C, dimensionless, > 0 (typically 0.5 .. 10)
//   gravity     g, m/s^2, > 0 (9.81 on Earth)
//   depth       h, m, > 0: the local water depth; a node over land (h <= 0) has no celerity
//   time_step   dt, s, > 0
// Throws InputError (no file location: the caller adds the deck's) when a parameter is not
// finite and positive.
double courant_spacing(double courant, double gravity, double depth, double time_step);

}  // namespace tetfront
