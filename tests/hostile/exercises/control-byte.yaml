id: hostile
kind: body
statement: "hostile"
title: "bell  here"
