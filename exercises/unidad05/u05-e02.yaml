id: u05-e02
number: 2
kind: concept
title: {es: "El tensor de inercia", en: "The inertia tensor"}
statement:
  es: "¿Qué es el tensor de inercia y para qué puede ser empleado?"
  en: "What is the inertia tensor and what can it be used for?"
answer:
  es: "Es una matriz que permite caracterizar la inercia rotacional de un cuerpo rígido. Entre sus aplicaciones se encuentra el cálculo de energía cinética, momento de impulso y es parte fundamental para la determinación de las ecuaciones dinámicas de un robot manipulador."
  en: "It is a matrix that characterizes the rotational inertia of a rigid body. Among its uses are computing the kinetic energy and the angular momentum, and it is a fundamental part of the dynamic equations of a robot manipulator."
keywords: [matriz, inercia rotacional, cuerpo rígido, energía cinética]
