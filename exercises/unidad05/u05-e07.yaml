id: u05-e07
number: 7
kind: concept
title: {es: "Principio de D'Alembert", en: "D'Alembert's principle"}
statement:
  es: "¿Qué indica el principio de D'Alembert?"
  en: "What does D'Alembert's principle state?"
answer:
  es: "Establece que si se introduce una fuerza ficticia adicional $-\\dot{\\mathbf{p}}_i$ en un cuerpo que no se encuentra en equilibrio, siendo $\\mathbf{p}_i$ el momento correspondiente a la partícula $i$, entonces cada partícula $i$ estará en equilibrio."
  en: "It states that if an additional fictitious force $-\\dot{\\mathbf{p}}_i$ is introduced on a body that is not in equilibrium, $\\mathbf{p}_i$ being the momentum of particle $i$, then every particle $i$ is in equilibrium."
keywords: [fuerza ficticia, equilibrio, momento]
