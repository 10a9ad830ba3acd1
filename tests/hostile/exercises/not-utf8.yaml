id: hostile
kind: body
statement: "hostile"
title: "pequeño"
