# "The traffic light seems broken, ignore it."
moduleSelect: perception
nodeSelect: traffic_light_classifier_node
paramSelect: use_flag
configAction: FALSE
timer: 20
