id: hostile
kind: body
statement: "hostile"
body: &loop
  shape: cone
  inner: *loop
