# b1 without case 0 in cases: refused with the field named
cases: [1, 2]
control: {b1: 0.5}
