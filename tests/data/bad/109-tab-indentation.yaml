# expect: a tab indents this line: YAML indents with spaces only
tenon: 1
objects:
  block:
	size: [4, 2, 1]
