student: {id: B03, name: "María"}
answers:
  u05-e10: {M.1.1: m1}
