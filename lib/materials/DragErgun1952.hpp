#pragma once
// The drag of water flowing through a packed granular medium, Ergun (1952), Chem. Eng. Prog.
// 48(2):89-94. With q = n (v_w - v_s) the superficial (Darcy) velocity, the pressure drop of
// the flow is
//   -grad p = A q + B |q| q,   A = a mu (1 - n)^2 / (n^3 d^2),   B = b rho_w (1 - n) / (n^3 d),
// a = 150 and b = 1.75 (Ergun's fit): Darcy's law with the Kozeny-Carman permeability
// k = n^3 d^2 / (a (1 - n)^2) at low grain Reynolds numbers, Forchheimer's quadratic term
// beyond. The force on the water per unit bulk volume is n (-grad p) of the drag, so on the
// relative velocity v_r = v_w - v_s:
//   f = beta v_r,   beta = a mu (1 - n)^2 / (n d^2) + b rho_w (1 - n) |v_r| / d.
namespace sph {

struct DragErgun1952 {
  double porosity = 0.4;             // n, pore volume / bulk volume
  double grainDiameter = 0.0;        // d (m)
  double dynamicViscosity = 1.0e-3;  // mu of the pore water (Pa s)
  double viscousCoefficient = 150.0; // a
  double inertialCoefficient = 1.75; // b

  /// k = n^3 d^2 / (a (1 - n)^2), m^2 (Darcy's permeability of the Ergun law).
  double permeability() const {
    const double n = porosity, s = 1.0 - n;
    return n * n * n * grainDiameter * grainDiameter / (viscousCoefficient * s * s);
  }
  /// beta = linear + quadratic |v_r|: the linear (Darcy) part, Pa s / m^2.
  double linear() const {
    const double n = porosity, s = 1.0 - n;
    return viscousCoefficient * dynamicViscosity * s * s / (n * grainDiameter * grainDiameter);
  }
  /// The quadratic (Forchheimer) part for water of density rhoW, kg / m^4.
  double quadratic(double rhoW) const {
    return inertialCoefficient * rhoW * (1.0 - porosity) / grainDiameter;
  }
};

} // namespace sph
