student: {id: B01, name: "Duplicated"}
answers:
  u05-e10:
    tau.1: "m1*d1_ddot"
    tau.1: "m2*d1_ddot"
