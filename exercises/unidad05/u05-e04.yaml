id: u05-e04
number: 4
kind: concept
title: {es: "Ventaja de Euler-Lagrange", en: "The advantage of Euler-Lagrange"}
statement:
  es: "¿Cuál es la ventaja del uso de las ecuaciones de Euler-Lagrange en lugar de las ecuaciones de Newton-Euler?"
  en: "What is the advantage of using the Euler-Lagrange equations instead of the Newton-Euler equations?"
answer:
  es: "La ventaja es que estas ecuaciones manejan una cierta estructura que permite comprender al sistema que se está analizando. Por ejemplo, empleando las ecuaciones EL es posible distinguir los términos correspondientes a los pares gravitacionales, fuerzas centrífugas y de Coriolis."
  en: "These equations have a structure that helps to understand the system being analysed. For example, with the EL equations one can tell apart the gravitational torques and the centrifugal and Coriolis forces."
keywords: [estructura, gravitacionales, centrífugas, Coriolis]
