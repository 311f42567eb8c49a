name: broken
objects: [block]
supports: [0
cases: [1]
