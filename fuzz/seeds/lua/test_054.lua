hop.deadbeat{model = hop.slip{}, control = 'x'}
