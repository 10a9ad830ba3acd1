# A column map for a Moodle quiz "Responses" export (robodyn check --columns).
student_id: ID number
name: [First name, Surname]
email: Email address
exercise: u05-e09
items:
  Response 1: mass
  Response 2: center_of_mass.3
  Response 3: numeric.mass
  Response 4: {exercise: u05-e10, item: G}
