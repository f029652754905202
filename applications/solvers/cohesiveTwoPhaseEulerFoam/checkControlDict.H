// Before createTime.H: see cohesiveInputChecks.H
checkControlDictBeforeTime(args);
