student: {id: B04, name: "Lost"}
answers:
  u05-e77:
    tau.1: "0"
  u05-e10:
    tau.9: "0"
    M.3.3: "Iz3"
