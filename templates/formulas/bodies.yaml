# General formulas of the body steps (solvers/body_solver.py). <<name>> is filled from the
# step's labels; a label that is a sympy object is printed with robodyn's LaTeX printer.
body.volume_element.cartesian:
  lhs: 'dV'
  rhs: 'dx \, dy \, dz'
body.volume_element.cylindrical:
  lhs: 'dV'
  rhs: 'r \, dr \, d\phi \, dz'
body.volume_element.spherical:
  lhs: 'dV'
  rhs: 'r^{2} \sin\theta \, dr \, d\theta \, d\phi'
body.volume_element.line:
  lhs: 'dm'
  rhs: '\lambda \, dz'
body.mass.integral:
  lhs: 'm'
  rhs: '\int_V <<density>> \, dV'
body.density.from_mass:
  lhs: '<<scale>>'
  rhs: '\frac{m}{V}'
body.com.integral:
  lhs: '<<axis>>_C'
  rhs: '\frac{1}{m} \int_V <<axis>> \, dm'
body.com.result:
  lhs: '\mathbf{p}_C'
body.inertia.integral.moment:
  lhs: 'I_{<<entry>>}^{C}'
  rhs: '\int_V \left( (<<a>> - <<a>>_C)^{2} + (<<b>> - <<b>>_C)^{2} \right) dm'
body.inertia.integral.product:
  lhs: 'I_{<<entry>>}^{C}'
  rhs: '-\int_V (<<a>> - <<a>>_C)(<<b>> - <<b>>_C) \, dm'
body.inertia_com.result:
  lhs: '\mathbf{I}^{C}'
body.frame.com:
  lhs: '\mathbf{p}_C^{<<frame>>}'
  rhs: 'R_C^{<<frame>>} \left( \mathbf{p}_C - \mathbf{o}_{<<frame>>} \right)'
body.frame.steiner:
  lhs: '\mathbf{I}^{<<frame>>}'
  rhs: 'R_C^{<<frame>>} \mathbf{I}^{C} (R_C^{<<frame>>})^T + m \left( (\mathbf{p}_C^{<<frame>>})^T \mathbf{p}_C^{<<frame>>} I_{3 \times 3} - \mathbf{p}_C^{<<frame>>} (\mathbf{p}_C^{<<frame>>})^T \right)'
body.frame.inverse:
  lhs: '\mathbf{I}^{C}'
  rhs: 'R_{<<frame>>}^{C} \mathbf{I}^{<<frame>>} (R_{<<frame>>}^{C})^T - m \left( (\mathbf{p}_{<<frame>>}^{C})^T \mathbf{p}_{<<frame>>}^{C} I_{3 \times 3} - \mathbf{p}_{<<frame>>}^{C} (\mathbf{p}_{<<frame>>}^{C})^T \right)'
body.numeric.mass:
  lhs: 'm'
body.numeric.center_of_mass:
  lhs: '\mathbf{p}_C'
body.numeric.inertia_com:
  lhs: '\mathbf{I}^{C}'
body.numeric.inertia:
  lhs: '\mathbf{I}^{<<frame>>}'
# point masses and composite bodies (solvers/bodies/composite.py); <<part>> is a part's name
body.point.mass:
  lhs: 'm'
body.point.com:
  lhs: '\mathbf{p}_C'
body.point.inertia:
  lhs: '\mathbf{I}^{C}'
body.part.mass.integral:
  lhs: 'm_{\mathrm{<<part>>}}'
body.part.mass.given:
  lhs: 'm_{\mathrm{<<part>>}}'
body.part.mass.point:
  lhs: 'm_{\mathrm{<<part>>}}'
body.part.attitude.rounded:
  lhs: 'A_{\mathrm{<<part>>}}'
body.part.attitude.floats:
  lhs: 'A_{\mathrm{<<part>>}}'
body.part.point:
  lhs: '\mathbf{p}_{\mathrm{<<part>>}}'
  rhs: '\mathbf{o}_{\mathrm{<<part>>}}'
body.part.at_origin:
  lhs: '\mathbf{p}_{\mathrm{<<part>>}}'
  rhs: '\mathbf{o}_{\mathrm{<<part>>}}'
body.part.own:
  lhs: '\mathbf{c}_{\mathrm{<<part>>}}'
body.part.inertia:
  lhs: '\mathbf{I}_{\mathrm{<<part>>}}'
body.part.center:
  lhs: '\mathbf{p}_{\mathrm{<<part>>}}'
  rhs: '\mathbf{o}_{\mathrm{<<part>>}} + \mathbf{c}_{\mathrm{<<part>>}}'
body.part.center.rotated:
  lhs: '\mathbf{p}_{\mathrm{<<part>>}}'
  rhs: '\mathbf{o}_{\mathrm{<<part>>}} + A_{\mathrm{<<part>>}} \mathbf{c}_{\mathrm{<<part>>}}'
body.part.rotated:
  lhs: 'A_{\mathrm{<<part>>}} \mathbf{I}_{\mathrm{<<part>>}} A_{\mathrm{<<part>>}}^T'
body.composite.mass:
  lhs: 'm'
  rhs: '<% for name, removed in parts %><% if removed %> - <% elif not loop.first %> + <% endif %>m_{\mathrm{<<name>>}}<% endfor %>'
body.composite.com:
  lhs: '\mathbf{p}_C'
  rhs: '\frac{1}{m} \left(<% for name, removed in parts %><% if removed %> - <% elif not loop.first %> + <% endif %>m_{\mathrm{<<name>>}} \mathbf{p}_{\mathrm{<<name>>}}<% endfor %> \right)'
body.part.same_centre:
  lhs: '\mathbf{I}_{\mathrm{<<part>>}}^{C}'
body.part.steiner:
  lhs: '\mathbf{d}_{\mathrm{<<part>>}}'
  rhs: '\mathbf{p}_{\mathrm{<<part>>}} - \mathbf{p}_C'
body.part.shifted:
  lhs: '\mathbf{I}_{\mathrm{<<part>>}}^{C}'
  rhs: 'A_{\mathrm{<<part>>}} \mathbf{I}_{\mathrm{<<part>>}} A_{\mathrm{<<part>>}}^T + m_{\mathrm{<<part>>}} \left( \mathbf{d}_{\mathrm{<<part>>}}^T \mathbf{d}_{\mathrm{<<part>>}} I_{3 \times 3} - \mathbf{d}_{\mathrm{<<part>>}} \mathbf{d}_{\mathrm{<<part>>}}^T \right)'
body.composite.inertia:
  lhs: '\mathbf{I}^{C}'
  rhs: '<% for name, removed in parts %><% if removed %> - <% elif not loop.first %> + <% endif %>\mathbf{I}_{\mathrm{<<name>>}}^{C}<% endfor %>'
body.frame.R.rounded:
  lhs: 'R_C^{<<frame>>}'
body.frame.R.floats:
  lhs: 'R_C^{<<frame>>}'
