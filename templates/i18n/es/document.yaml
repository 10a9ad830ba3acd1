# Strings of the document itself (headings, table of contents...), Spanish.
document:
  exercise: "Ejercicio"
  solution: "Solución"
  contents: "Índice"
  default_title: "Respuestas de ejercicios"
  problem_sheet_title: "Ejercicios"
  where: "donde:"
  "true": "verdadero"
  "false": "falso"
  figure: "Figura"
  robot_figure: "Robot en su configuración cero con los sistemas de referencia de Denavit-Hartenberg."
  body_figure: "Cuerpo y sistemas de referencia."
  babel: "spanish,es-noshorthands"
