# A careful student: everything right but G_2's sign.
student: {id: S01, name: "Lucía Fernández"}
answers:
  u05-e10:
    tau.1: "(m1+m2+m3)*d1_ddot - m3*(L3+l3)*(theta2_ddot*sin(theta2) + theta2_dot**2*cos(theta2))"
    M.1.1: "m1 + m2 + m3"
    G.2: "-g m3 (L3 + l3) cos(theta2)"
  u05-e09:
    center_of_mass: '\begin{pmatrix} 0 \\ 0 \\ \frac{h}{4} \end{pmatrix}'
    numeric.mass: "2827.43 g"
