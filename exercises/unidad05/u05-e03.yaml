id: u05-e03
number: 3
kind: concept
title: {es: "Ventaja de Newton-Euler", en: "The advantage of Newton-Euler"}
statement:
  es: "¿Cuál es la ventaja del uso de las ecuaciones de Newton-Euler?"
  en: "What is the advantage of using the Newton-Euler equations?"
answer:
  es: "Su ventaja radica en que se trata de un procedimiento iterativo que puede ser programado fácilmente en una computadora para obtener las ecuaciones dinámicas de un sistema."
  en: "Its advantage is that it is an iterative procedure that is easily programmed on a computer to obtain the dynamic equations of a system."
keywords: [iterativo, computadora]
