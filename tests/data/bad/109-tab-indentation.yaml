# expect: tab character may not be used as indentation
tenon: 1
objects:
  block:
	size: [4, 2, 1]
