# Unit 05, exercise 1 (source: Miranda Colorado, "Respuestas de ejercicios Unidad 05", 2016)
id: u05-e01
number: 1
kind: concept
title: {es: "Ecuaciones dinámicas", en: "Dynamic equations"}
statement:
  es: "¿Qué son las ecuaciones dinámicas y cuáles son dos tipos de problemas en los cuales se pueden aplicar?"
  en: "What are the dynamic equations, and what are two kinds of problems in which they can be applied?"
answer:
  es: "Se trata de un conjunto de ecuaciones que permiten describir el movimiento de un sistema, como el caso de un sistema robótico. Dichas ecuaciones permiten describir el movimiento de dicho sistema a partir de los pares o fuerzas ejercidos por los actuadores o por las fuerzas externas que le son aplicadas. Los problemas en los que se pueden aplicar dichas ecuaciones pueden ser: de control y de simulación."
  en: "They are a set of equations that describe the motion of a system, such as a robotic system, from the torques or forces exerted by the actuators or by the external forces applied to it. Two kinds of problems where they apply are control and simulation."
keywords: [movimiento, pares, fuerzas, control, simulación]
