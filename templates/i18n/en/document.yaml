# Strings of the document itself (headings, table of contents...), English.
document:
  exercise: "Exercise"
  solution: "Solution"
  contents: "Contents"
  default_title: "Exercise solutions"
  problem_sheet_title: "Exercises"
  where: "where:"
  "true": "true"
  "false": "false"
  figure: "Figure"
  robot_figure: "The robot in its zero configuration with its Denavit-Hartenberg frames."
  body_figure: "The body and its frames."
  babel: "english"
