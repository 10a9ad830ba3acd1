id: u05-e06
number: 6
kind: concept
title: {es: "Principio del trabajo virtual", en: "The principle of virtual work"}
statement:
  es: "¿Qué indica el principio del trabajo virtual?"
  en: "What does the principle of virtual work state?"
answer:
  es: "Indica que el trabajo realizado por las fuerzas externas correspondientes a cualquier conjunto de desplazamientos virtuales es cero."
  en: "It states that the work done by the external forces for any set of virtual displacements is zero."
keywords: [trabajo, desplazamientos virtuales, cero]
