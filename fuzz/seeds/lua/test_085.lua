hop.slip{spring = 'cubic'}
