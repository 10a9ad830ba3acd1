# General formulas of the robot steps (solvers/kinematics.py, newton_euler.py,
# euler_lagrange.py, factorization.py). <<name>> is filled from the step's labels
# (i: this frame, p: the previous one, c: the next one, e: the tool frame).
# Statement-only steps have an empty lhs.

# --- kinematics -------------------------------------------------------------------------
kin.dh_table.modified:
  columns: ['i', '\alpha_{i-1}', 'a_{i-1}', 'd_i', '\theta_i']
kin.dh_table.standard:
  columns: ['i', '\alpha_i', 'a_i', 'd_i', '\theta_i']
kin.link_transform.modified:
  lhs: 'T_{<<i>>}^{<<p>>}'
  rhs: 'R_X(\alpha_{<<p>>}) \, D_X(a_{<<p>>}) \, R_Z(\theta_{<<i>>}) \, D_Z(d_{<<i>>})'
kin.link_transform.standard:
  lhs: 'T_{<<i>>}^{<<p>>}'
  rhs: 'R_Z(\theta_{<<i>>}) \, D_Z(d_{<<i>>}) \, D_X(a_{<<i>>}) \, R_X(\alpha_{<<i>>})'
kin.compose:
  lhs: 'T_{<<i>>}^{0}'
  rhs: 'T_{<<p>>}^{0} T_{<<i>>}^{<<p>>}'
kin.done:
  lhs: ''
kin.com:
  lhs: '\begin{pmatrix} \mathbf{p}_{C_{<<i>>}}^{0} \\ 1 \end{pmatrix}'
  rhs: 'T_{<<i>>}^{0} \begin{pmatrix} \mathbf{p}_{C_{<<i>>}}^{<<i>>} \\ 1 \end{pmatrix}'
kin.jv:
  lhs: 'J_{\mathbf{v}_{C_{<<i>>}}}^{0}'
  rhs: '\frac{\partial \mathbf{p}_{C_{<<i>>}}^{0}}{\partial \mathbf{q}}'
kin.jw:
  lhs: 'J_{\boldsymbol{\omega}_{<<i>>}}^{0}'
  rhs: '\begin{pmatrix} \rho_1 \mathbf{z}_1^{0} & \cdots & \rho_{<<i>>} \mathbf{z}_{<<i>>}^{0} & 0 & \cdots & 0 \end{pmatrix}'
kin.jw_link:
  lhs: 'J_{\boldsymbol{\omega}_{<<i>>}}^{C_{<<i>>}}'
  rhs: '(R_{<<i>>}^{0})^T J_{\boldsymbol{\omega}_{<<i>>}}^{0}'

# --- Newton-Euler, modified DH (Craig) --------------------------------------------------
ne.initial.omega:
  lhs: '\boldsymbol{\omega}_{0}^{0}'
ne.initial.omegadot:
  lhs: '\dot{\boldsymbol{\omega}}_{0}^{0}'
ne.initial.vdot:
  lhs: '\dot{\mathbf{v}}_{0}^{0}'
  rhs: '-\mathbf{g}^{0}'
ne.initial.force:
  lhs: '\mathbf{f}_{<<e>>}^{<<e>>}'
ne.initial.moment:
  lhs: '\mathbf{n}_{<<e>>}^{<<e>>}'
ne.outward.omega.revolute:
  lhs: '\boldsymbol{\omega}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \boldsymbol{\omega}_{<<p>>}^{<<p>>} + \dot{\theta}_{<<i>>} \mathbf{z}_{<<i>>}^{<<i>>}'
ne.outward.omega.prismatic:
  lhs: '\boldsymbol{\omega}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \boldsymbol{\omega}_{<<p>>}^{<<p>>}'
ne.outward.omegadot.revolute:
  lhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>} + R_{<<p>>}^{<<i>>} \boldsymbol{\omega}_{<<p>>}^{<<p>>} \times \dot{\theta}_{<<i>>} \mathbf{z}_{<<i>>}^{<<i>>} + \ddot{\theta}_{<<i>>} \mathbf{z}_{<<i>>}^{<<i>>}'
ne.outward.omegadot.prismatic:
  lhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>}'
ne.outward.vdot.revolute:
  lhs: '\dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \left( \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>} \times \mathbf{p}_{<<i>>}^{<<p>>} + \boldsymbol{\omega}_{<<p>>}^{<<p>>} \times (\boldsymbol{\omega}_{<<p>>}^{<<p>>} \times \mathbf{p}_{<<i>>}^{<<p>>}) + \dot{\mathbf{v}}_{<<p>>}^{<<p>>} \right)'
ne.outward.vdot.prismatic:
  lhs: '\dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<p>>}^{<<i>>} \left[ \dot{\mathbf{v}}_{<<p>>}^{<<p>>} + \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>} \times \mathbf{p}_{<<i>>}^{<<p>>} + \boldsymbol{\omega}_{<<p>>}^{<<p>>} \times (\boldsymbol{\omega}_{<<p>>}^{<<p>>} \times \mathbf{p}_{<<i>>}^{<<p>>}) \right] + 2 \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \dot{d}_{<<i>>} \mathbf{z}_{<<i>>}^{<<i>>} + \ddot{d}_{<<i>>} \mathbf{z}_{<<i>>}^{<<i>>}'
ne.outward.vcdot:
  lhs: '\dot{\mathbf{v}}_{C_{<<i>>}}^{<<i>>}'
  rhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} \times \mathbf{p}_{C_{<<i>>}}^{<<i>>} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times (\boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{p}_{C_{<<i>>}}^{<<i>>}) + \dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
ne.outward.force:
  lhs: '\mathbf{F}_{<<i>>}^{<<i>>}'
  rhs: 'm_{<<i>>} \dot{\mathbf{v}}_{C_{<<i>>}}^{<<i>>}'
ne.outward.moment:
  lhs: '\mathbf{N}_{<<i>>}^{<<i>>}'
  rhs: '\mathbf{I}_{<<i>>}^{C_{<<i>>}} \dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{I}_{<<i>>}^{C_{<<i>>}} \boldsymbol{\omega}_{<<i>>}^{<<i>>}'
ne.inward.force:
  lhs: '\mathbf{f}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<c>>}^{<<i>>} \mathbf{f}_{<<c>>}^{<<c>>} + \mathbf{F}_{<<i>>}^{<<i>>}'
ne.inward.moment:
  lhs: '\mathbf{n}_{<<i>>}^{<<i>>}'
  rhs: '\mathbf{N}_{<<i>>}^{<<i>>} + R_{<<c>>}^{<<i>>} \mathbf{n}_{<<c>>}^{<<c>>} + \mathbf{p}_{C_{<<i>>}}^{<<i>>} \times \mathbf{F}_{<<i>>}^{<<i>>} + \mathbf{p}_{<<c>>}^{<<i>>} \times R_{<<c>>}^{<<i>>} \mathbf{f}_{<<c>>}^{<<c>>}'
ne.inward.moment_not_needed:
  lhs: ''
ne.inward.tau.revolute:
  lhs: '\tau_{<<i>>}'
  rhs: '(\mathbf{n}_{<<i>>}^{<<i>>})^T \mathbf{z}_{<<i>>}^{<<i>>}'
ne.inward.tau.prismatic:
  lhs: '\tau_{<<i>>}'
  rhs: '(\mathbf{f}_{<<i>>}^{<<i>>})^T \mathbf{z}_{<<i>>}^{<<i>>}'
ne.result:
  entries: 'tau'
  lhs: '\boldsymbol{\tau}'
ne.tool_wrench:
  lhs: 'J_{<<e>>}^T(\mathbf{q}) \mathbf{w}'
  rhs: 'J_{<<e>>}^T \begin{pmatrix} \mathbf{f}_{<<e>>}^{0} \\ \mathbf{n}_{<<e>>}^{0} \end{pmatrix}'

# --- Newton-Euler, standard DH (Luh-Walker-Paul; frame i at the far end of link i) -------
ne.std.outward.omega.revolute:
  lhs: '\boldsymbol{\omega}_{<<i>>}^{<<i>>}'
  rhs: '(R_{<<i>>}^{<<p>>})^T \left( \boldsymbol{\omega}_{<<p>>}^{<<p>>} + \dot{q}_{<<i>>} \mathbf{z}_{0} \right)'
ne.std.outward.omega.prismatic:
  lhs: '\boldsymbol{\omega}_{<<i>>}^{<<i>>}'
  rhs: '(R_{<<i>>}^{<<p>>})^T \boldsymbol{\omega}_{<<p>>}^{<<p>>}'
ne.std.outward.omegadot.revolute:
  lhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>}'
  rhs: '(R_{<<i>>}^{<<p>>})^T \left( \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>} + \boldsymbol{\omega}_{<<p>>}^{<<p>>} \times \dot{q}_{<<i>>} \mathbf{z}_{0} + \ddot{q}_{<<i>>} \mathbf{z}_{0} \right)'
ne.std.outward.omegadot.prismatic:
  lhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>}'
  rhs: '(R_{<<i>>}^{<<p>>})^T \dot{\boldsymbol{\omega}}_{<<p>>}^{<<p>>}'
ne.std.outward.vdot.revolute:
  lhs: '\dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
  rhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} \times \mathbf{p}_{<<i>>}^{*} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times (\boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{p}_{<<i>>}^{*}) + (R_{<<i>>}^{<<p>>})^T \dot{\mathbf{v}}_{<<p>>}^{<<p>>}'
ne.std.outward.vdot.prismatic:
  lhs: '\dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
  rhs: '(R_{<<i>>}^{<<p>>})^T \left( \dot{\mathbf{v}}_{<<p>>}^{<<p>>} + \ddot{q}_{<<i>>} \mathbf{z}_{0} \right) + \dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} \times \mathbf{p}_{<<i>>}^{*} + 2 \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times (R_{<<i>>}^{<<p>>})^T \dot{q}_{<<i>>} \mathbf{z}_{0} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times (\boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{p}_{<<i>>}^{*})'
ne.std.outward.vcdot:
  lhs: '\dot{\mathbf{v}}_{C_{<<i>>}}^{<<i>>}'
  rhs: '\dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} \times \mathbf{p}_{C_{<<i>>}}^{<<i>>} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times (\boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{p}_{C_{<<i>>}}^{<<i>>}) + \dot{\mathbf{v}}_{<<i>>}^{<<i>>}'
ne.std.outward.force:
  lhs: '\mathbf{F}_{<<i>>}^{<<i>>}'
  rhs: 'm_{<<i>>} \dot{\mathbf{v}}_{C_{<<i>>}}^{<<i>>}'
ne.std.outward.moment:
  lhs: '\mathbf{N}_{<<i>>}^{<<i>>}'
  rhs: '\mathbf{I}_{<<i>>}^{C_{<<i>>}} \dot{\boldsymbol{\omega}}_{<<i>>}^{<<i>>} + \boldsymbol{\omega}_{<<i>>}^{<<i>>} \times \mathbf{I}_{<<i>>}^{C_{<<i>>}} \boldsymbol{\omega}_{<<i>>}^{<<i>>}'
ne.std.inward.tool_force:
  lhs: '\mathbf{f}_{<<e>>}^{<<i>>}'
  rhs: 'R_{<<e>>}^{<<i>>} \mathbf{f}_{<<e>>}^{<<e>>}'
ne.std.inward.tool_moment:
  lhs: '\mathbf{n}_{<<e>>}^{<<i>>}'
  rhs: 'R_{<<e>>}^{<<i>>} \mathbf{n}_{<<e>>}^{<<e>>} + \mathbf{p}_{<<e>>}^{<<i>>} \times R_{<<e>>}^{<<i>>} \mathbf{f}_{<<e>>}^{<<e>>}'
ne.std.inward.force:
  lhs: '\mathbf{f}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<c>>}^{<<i>>} \mathbf{f}_{<<c>>}^{<<c>>} + \mathbf{F}_{<<i>>}^{<<i>>}'
ne.std.inward.moment:
  lhs: '\mathbf{n}_{<<i>>}^{<<i>>}'
  rhs: 'R_{<<c>>}^{<<i>>} \mathbf{n}_{<<c>>}^{<<c>>} + \mathbf{p}_{<<i>>}^{*} \times R_{<<c>>}^{<<i>>} \mathbf{f}_{<<c>>}^{<<c>>} + (\mathbf{p}_{<<i>>}^{*} + \mathbf{p}_{C_{<<i>>}}^{<<i>>}) \times \mathbf{F}_{<<i>>}^{<<i>>} + \mathbf{N}_{<<i>>}^{<<i>>}'
ne.std.inward.tau.revolute:
  lhs: '\tau_{<<i>>}'
  rhs: '(\mathbf{n}_{<<i>>}^{<<i>>})^T (R_{<<i>>}^{<<p>>})^T \mathbf{z}_{0}'
ne.std.inward.tau.prismatic:
  lhs: '\tau_{<<i>>}'
  rhs: '(\mathbf{f}_{<<i>>}^{<<i>>})^T (R_{<<i>>}^{<<p>>})^T \mathbf{z}_{0}'

# --- Euler-Lagrange ------------------------------------------------------------------------
el.kinetic.translational:
  lhs: 'm_{<<i>>} (J_{\mathbf{v}_{C_{<<i>>}}}^{0})^T J_{\mathbf{v}_{C_{<<i>>}}}^{0}'
el.kinetic.rotational:
  lhs: '(J_{\boldsymbol{\omega}_{<<i>>}}^{C_{<<i>>}})^T \mathbf{I}_{C_{<<i>>}}^{C_{<<i>>}} J_{\boldsymbol{\omega}_{<<i>>}}^{C_{<<i>>}}'
el.kinetic.mass_matrix:
  lhs: 'M(\mathbf{q})'
  rhs: '\sum_{i} \left( m_i (J_{\mathbf{v}_{C_i}}^{0})^T J_{\mathbf{v}_{C_i}}^{0} + (J_{\boldsymbol{\omega}_i}^{C_i})^T \mathbf{I}_{C_i}^{C_i} J_{\boldsymbol{\omega}_i}^{C_i} \right)'
el.kinetic.total:
  lhs: 'T'
  rhs: 'T_v + T_\omega = \frac{1}{2} \dot{\mathbf{q}}^T M(\mathbf{q}) \dot{\mathbf{q}}'
el.potential:
  lhs: 'U(\mathbf{q})'
  rhs: '-\sum_{i} m_i (\mathbf{p}_{C_i}^{0})^T \mathbf{g}^{0}'
el.lagrangian:
  lhs: 'L'
  rhs: 'T(\mathbf{q}, \dot{\mathbf{q}}) - U(\mathbf{q})'
el.tool_wrench:
  lhs: 'J_{<<e>>}^T \begin{pmatrix} \mathbf{f}_{<<e>>}^{0} \\ \mathbf{n}_{<<e>>}^{0} \end{pmatrix}'
el.dL_dqd:
  lhs: '\frac{\partial L}{\partial \dot{q}_{<<i>>}}'
el.ddt_dL_dqd:
  lhs: '\frac{d}{dt} \frac{\partial L}{\partial \dot{q}_{<<i>>}}'
el.dL_dq:
  lhs: '\frac{\partial L}{\partial q_{<<i>>}}'
el.tau:
  lhs: '\tau_{<<i>>}'
  rhs: '\frac{d}{dt} \frac{\partial L}{\partial \dot{q}_{<<i>>}} - \frac{\partial L}{\partial q_{<<i>>}}'
el.tau.wrench:
  lhs: '\tau_{<<i>>}'
  rhs: '\frac{d}{dt} \frac{\partial L}{\partial \dot{q}_{<<i>>}} - \frac{\partial L}{\partial q_{<<i>>}} + \left( J_{<<e>>}^T \mathbf{F}_{<<e>>} \right)_{<<i>>}'
el.result:
  entries: 'tau'
  lhs: '\boldsymbol{\tau}'

# --- factorization -------------------------------------------------------------------------
fact.model:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q})'
  rhs: '\boldsymbol{\Gamma}'
fact.model.motor:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + M_m \ddot{\mathbf{q}}'
  rhs: '\boldsymbol{\Gamma}'
fact.model.friction:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + \boldsymbol{\tau}_f(\dot{\mathbf{q}})'
  rhs: '\boldsymbol{\Gamma}'
fact.model.wrench:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + J_e^T(\mathbf{q}) \mathbf{w}'
  rhs: '\boldsymbol{\Gamma}'
fact.model.motor_friction:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + M_m \ddot{\mathbf{q}} + \boldsymbol{\tau}_f(\dot{\mathbf{q}})'
  rhs: '\boldsymbol{\Gamma}'
fact.model.motor_wrench:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + M_m \ddot{\mathbf{q}} + J_e^T(\mathbf{q}) \mathbf{w}'
  rhs: '\boldsymbol{\Gamma}'
fact.model.friction_wrench:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + \boldsymbol{\tau}_f(\dot{\mathbf{q}}) + J_e^T(\mathbf{q}) \mathbf{w}'
  rhs: '\boldsymbol{\Gamma}'
fact.model.motor_friction_wrench:
  lhs: 'M(\mathbf{q}) \ddot{\mathbf{q}} + C(\mathbf{q}, \dot{\mathbf{q}}) \dot{\mathbf{q}} + G(\mathbf{q}) + M_m \ddot{\mathbf{q}} + \boldsymbol{\tau}_f(\dot{\mathbf{q}}) + J_e^T(\mathbf{q}) \mathbf{w}'
  rhs: '\boldsymbol{\Gamma}'
fact.M:
  entries: 'M'
  lhs: 'M(\mathbf{q})'
  rhs: '\frac{\partial \boldsymbol{\tau}}{\partial \ddot{\mathbf{q}}}'
fact.M.links:
  lhs: 'M(\mathbf{q})'
  rhs: '\frac{\partial \boldsymbol{\tau}_{\mathrm{links}}}{\partial \ddot{\mathbf{q}}}'
fact.G.wrench:
  lhs: 'G(\mathbf{q})'
  rhs: '\boldsymbol{\tau}(\mathbf{q}, \mathbf{0}, \mathbf{0}) \big|_{\mathbf{w} = \mathbf{0}}'
fact.C:
  entries: 'C'
  lhs: 'C(\mathbf{q}, \dot{\mathbf{q}})'
  rhs: '\left( \sum_{i} \frac{1}{2} \left( \frac{\partial M_{kj}}{\partial q_i} + \frac{\partial M_{ki}}{\partial q_j} - \frac{\partial M_{ij}}{\partial q_k} \right) \dot{q}_i \right)_{kj}'
fact.G:
  entries: 'G'
  lhs: 'G(\mathbf{q})'
  rhs: '\boldsymbol{\tau}(\mathbf{q}, \mathbf{0}, \mathbf{0})'
fact.Mdot:
  lhs: '\dot{M}'
  rhs: '\sum_{i} \frac{\partial M}{\partial q_i} \dot{q}_i'
fact.Mdot_minus_2C:
  lhs: '\dot{M} - 2C'
fact.skew.holds:
  lhs: '(\dot{M} - 2C)^T'
  rhs: '-(\dot{M} - 2C)'
fact.skew.fails:
  lhs: '(\dot{M} - 2C)^T'
  rhs: '\neq -(\dot{M} - 2C)'

# --- drive train (solvers/robots/drive.py) ---------------------------------------------------
drive.motor:
  lhs: 'M_m'
  rhs: '\operatorname{diag}\left( n_i^2 I_{m_i} \right)'
drive.friction:
  lhs: '\boldsymbol{\tau}_f(\dot{\mathbf{q}})'
  rhs: '\left( b_i \dot{q}_i + f_{c_i} \operatorname{sgn}(\dot{q}_i) \right)_i'
drive.tau.motor:
  lhs: '\boldsymbol{\tau}'
  rhs: '\boldsymbol{\tau}_{\mathrm{links}} + M_m \ddot{\mathbf{q}}'
drive.tau.friction:
  lhs: '\boldsymbol{\tau}'
  rhs: '\boldsymbol{\tau}_{\mathrm{links}} + \boldsymbol{\tau}_f(\dot{\mathbf{q}})'
drive.tau.motor_friction:
  lhs: '\boldsymbol{\tau}'
  rhs: '\boldsymbol{\tau}_{\mathrm{links}} + M_m \ddot{\mathbf{q}} + \boldsymbol{\tau}_f(\dot{\mathbf{q}})'

# --- numbers at the exercise's state (solvers/robots/numbers.py) ---------------------------
robot.numeric.state.q:
  lhs: '\mathbf{q}'
robot.numeric.state.qd:
  lhs: '\dot{\mathbf{q}}'
robot.numeric.state.qdd:
  lhs: '\ddot{\mathbf{q}}'
robot.numeric.M:
  lhs: 'M(\mathbf{q})'
robot.numeric.M_motor:
  lhs: 'M_m'
robot.numeric.C:
  lhs: 'C(\mathbf{q}, \dot{\mathbf{q}})'
robot.numeric.G:
  lhs: 'G(\mathbf{q})'
robot.numeric.friction:
  lhs: '\boldsymbol{\tau}_f(\dot{\mathbf{q}})'
robot.numeric.tool_wrench_torque:
  lhs: 'J_e^T(\mathbf{q}) \mathbf{w}'
robot.numeric.tau:
  lhs: '\boldsymbol{\tau}'

# --- CSE form (solvers/cse_solution.py): an entry of each output ---------------------------
fast.block.tau:
  entry: '\tau_{<<i>>}'
fast.block.M:
  entry: 'M_{<<i>><<j>>}'
fast.block.C:
  entry: 'C_{<<i>><<j>>}'
fast.block.G:
  entry: 'G_{<<i>>}'
fast.block.tool_wrench_torque:
  entry: '(J_e^T \mathbf{w})_{<<i>>}'
