# The source document's own final results (Miranda Colorado 2016, Unit 05), written as a
# student would hand them in, to check the source against robodyn's solutions:
#   robodyn check exercises/unidad05/source-answers.yaml --key exercises/unidad05
# Expected: everything is right except exercise 10's tau_1 and M_11 (and so the whole M),
# where the source drops the slider's own mass m_1 (m_1 d1_ddot). Sines and cosines are
# written out (\sin\theta_2 for the source's s_2).
student: {id: fuente, name: "Documento fuente (Miranda Colorado 2016)"}
answers:
  u05-e08:
    inertia.1: >-
      \begin{pmatrix}
      \frac{1}{3}m(a^2+c^2) & -\frac{1}{4}mab & -\frac{1}{4}mbc \\
      -\frac{1}{4}mab & \frac{1}{3}m(b^2+c^2) & -\frac{1}{4}mac \\
      -\frac{1}{4}mbc & -\frac{1}{4}mac & \frac{1}{3}m(a^2+b^2)
      \end{pmatrix}
  u05-e09:
    center_of_mass: '\begin{pmatrix} 0 \\ 0 \\ \frac{h}{4} \end{pmatrix}'
    inertia.1: >-
      \begin{pmatrix}
      \frac{3}{20}mR^2 + \frac{1}{10}mh^2 & 0 & 0 \\
      0 & \frac{3}{20}mR^2 + \frac{1}{10}mh^2 & 0 \\
      0 & 0 & \frac{3}{10}R^2m
      \end{pmatrix}
    numeric.mass: "2827.43 g"
    numeric.inertia.1: "[[7.0686e6, 0, 0], [0, 7.0686e6, 0], [0, 0, 8.4823e6]] g*mm^2"
  u05-e10:
    tau.1: '(m_2 + m_3) \ddot{d}_1 - m_3 (L_3 + l_3) \ddot{\theta}_2 \sin\theta_2 - m_3 (L_3 + l_3) \dot{\theta}_2^2 \cos\theta_2'
    tau.2: >-
      -m_3 (L_3 + l_3) \ddot{d}_1 \sin\theta_2
      + (I_{x_3} \sin^2\theta_3 + I_{y_3} \cos^2\theta_3 + m_3 (L_3 + l_3)^2 + I_{z_2}) \ddot{\theta}_2
      + 2(I_{x_3} - I_{y_3}) \dot{\theta}_2 \dot{\theta}_3 \sin\theta_3 \cos\theta_3
      + m_3 g (L_3 + l_3) \cos\theta_2
    tau.3: 'I_{z_3} \ddot{\theta}_3 + (-I_{x_3} + I_{y_3}) \dot{\theta}_2^2 \sin\theta_3 \cos\theta_3'
    M: >-
      \begin{pmatrix}
      m_2 + m_3 & -m_3 (L_3 + l_3) \sin\theta_2 & 0 \\
      -m_3 (L_3 + l_3) \sin\theta_2 & I_{x_3} \sin^2\theta_3 + I_{y_3} \cos^2\theta_3 + m_3 (L_3 + l_3)^2 + I_{z_2} & 0 \\
      0 & 0 & I_{z_3}
      \end{pmatrix}
    M.1.1: '$m_2 + m_3$'
    M.1.2: '-m_3 (L_3 + l_3) \sin\theta_2'
    M.2.2: 'I_{x_3} \sin^2\theta_3 + I_{y_3} \cos^2\theta_3 + m_3 (L_3 + l_3)^2 + I_{z_2}'
    M.3.3: 'I_{z_3}'
    C: >-
      \begin{pmatrix}
      0 & -m_3 (L_3 + l_3) \dot{\theta}_2 \cos\theta_2 & 0 \\
      0 & (I_{x_3} - I_{y_3}) \dot{\theta}_3 \sin\theta_3 \cos\theta_3 & (I_{x_3} - I_{y_3}) \dot{\theta}_2 \sin\theta_3 \cos\theta_3 \\
      0 & (-I_{x_3} + I_{y_3}) \dot{\theta}_2 \sin\theta_3 \cos\theta_3 & 0
      \end{pmatrix}
    G: '\begin{pmatrix} 0 \\ m_3 g (L_3 + l_3) \cos\theta_2 \\ 0 \end{pmatrix}'
