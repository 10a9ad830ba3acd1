student: {id: B02, name: "Broken"}
answers:
  u05-e10:
    tau.1: m1: d1_ddot
    M.1.1: m1
