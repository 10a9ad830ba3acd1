id: u05-e05
number: 5
kind: concept
title: {es: "Coordenadas generalizadas", en: "Generalized coordinates"}
statement:
  es: "Indique qué son las coordenadas generalizadas y a qué corresponden de modo general en un robot manipulador."
  en: "State what generalized coordinates are and what they correspond to, in general, in a robot manipulator."
answer:
  es: "Se trata de un conjunto $r$ de coordenadas $q_k$, $k = 1, \\dots, r$, linealmente independientes que, junto con las restricciones de un sistema, permiten especificar unívocamente la configuración de un sistema de $r$ grados de libertad."
  en: "They are a set of $r$ linearly independent coordinates $q_k$, $k = 1, \\dots, r$, which, together with the constraints of a system, uniquely specify the configuration of a system with $r$ degrees of freedom. In a manipulator they are, in general, the joint variables."
keywords: [linealmente independientes, restricciones, configuración, grados de libertad]
