# Numbers written as YAML numbers count as their text; the seed's tau_1 (m_1 missing).
student: {id: S02, name: "Pablo Ruiz"}
answers:
  u05-e09:
    center_of_mass.1: 0
    numeric.mass: 2827.430
  u05-e10:
    tau.1: '(m_2 + m_3) \ddot{d}_1 - m_3 (L_3 + l_3) \ddot{\theta}_2 \sin\theta_2 - m_3 (L_3 + l_3) \dot{\theta}_2^2 \cos\theta_2'
