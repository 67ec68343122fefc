# Talk that is not about how the vehicle drives: anchors for the offline relevance check
# (the nearest anchor here competing with the nearest driving entry). Not part of the eval set.
anchors:
  - Play some jazz.
  - Put on my running playlist.
  - Turn the music down a little.
  - Skip this song.
  - Turn up the volume.
  - What's the weather going to be like tomorrow?
  - Is it going to rain this afternoon?
  - What's the capital of Australia?
  - Who won the football game last night?
  - Tell me a joke.
  - How many calories are in a banana?
  - Call my mom.
  - Send a message to Alex saying I'll be late.
  - Read my last email.
  - Remind me to buy milk.
  - Set an alarm for seven tomorrow.
  - What time is it in Tokyo?
  - It's too cold in here, turn up the heat.
  - Make the air conditioning cooler.
  - Can you recommend a good restaurant?
  - I'm hungry, are there any snacks?
  - My phone is almost out of battery.
  - Connect to my phone via bluetooth.
  - What's the news today?
  - How do you say thank you in Japanese?
  - I had a terrible day at work.
  - Did you see that movie yesterday?
  - My brother got a new job.
  - I think I left the stove on at home.
  - Tell me about the history of this city.
  - What's two plus two?
  - Translate this sentence into French.
  - Order a pizza for tonight.
  - Book a table for four at eight.
  - How tall is the Eiffel Tower?
  - That building is beautiful.
  - The sunset looks amazing.
  - Let's talk about something else.
  - Can you hear me?
  - Thanks, that was helpful.
  - I love this car's seats.
  - Recline my seat a bit.
  - Heat my seat please.
  - How long is the flight to London?
  - What's the score of the basketball game?
  - Play the next episode of my podcast.
  - Good morning!
  - Never mind.
  - How are you today?
  - Search for vegetarian recipes.
  - Charge my phone.
  - Dim the screen brightness.
  - Which planet is the largest?
  - Who wrote this book?
  - I'm feeling sleepy.
  - What's my schedule for today?
  - Add eggs to my shopping list.
  - Lower the fan speed of the air conditioner.
  - Open the window a bit.
  - Close the sunroof please.
  - Lock the doors.
  - Pop the boot open.
# Things in the cabin that driving words can be about ("turn the music down", "fan speed"): a
# clause that names one of these is about the cabin, not the driving.
objects:
  - 'music'
  # the car's body: not how it drives (docs/autoir.md: relevant is "an instruction about how the
  # vehicle drives"), so a window, the sunroof, a door or the boot is about the cabin
  - 'windows?'
  - '(sun|moon) ?roof'
  - '(open|close|shut|pop|lock|unlock)\w* (the |my |our |your )?(boot|trunk|tailgate|hatch)\b'
  - '^\s*(open|close|shut|lock|unlock)\w* (the |my |all |all the |both )?(rear |front |back |passenger |driver''?s? |side |car )*doors?\b'
  - 'songs?'
  # how one speaks is no driving: "can you speak more slowly? my english is not so good"
  - '\b(speak|talk|say (it|that)|repeat (it|that)|explain)\w* (a (bit|little) )?(more |much )?(slow\w*|fast\w*|quick\w*)'
  # nor how one reads out: "read out the cancellation terms again, slowly" (not "read the sign and
  # slow down")
  - '\b(read|repeat|spell)\w*( (?!(and|then|but|so|please)\b)[\w''-]+){0,7} ,? ?(a (bit|little) )?(more |much )?(slowly|slower|quickly|quicker|faster)\b'
  - 'radio'
  - '\bcb\b'  # the citizens' band radio of the cab
  - 'volume'
  - 'podcasts?'
  - 'playlists?'
  - 'tracks?'
  - 'fan'
  - '(cabin|interior|reading|dome|ambient|mood|inside) lights?'
  - 'lights? (inside|in here|in the back|in the cabin|on the ceiling|over my seat|above me)\b'  # "dim the light inside the car"
  - '(dim|brighten)\w* (the |that |this )?lights?\b'
  - 'bass'
  - 'treble'
  - 'tunes?'
  - 'air ?con\w*'
  - 'ac'
  - 'a/c'
  - 'heat'
  - 'heating'
  - 'heater'
  - 'temperature'
  - 'seats?'
  - 'screen'
  - 'brightness'
  - 'phones?'
  - 'internet'
  - 'wi-?fi'
  - 'download\w*'
  - 'battery'
  - 'alarm'
  - 'messages?'
  - 'e-?mails?'
  - 'videos?'
  - 'movies?'
  - 'episodes?'
  - 'podcast'
  - 'audio'
  - '(?<!prefer )(?<!rather )(?<!suggest )(?<!propose )(?<!wish )(?<!that )(?<!could )(?<!can )(?<!shall )(?<!should )(?<!would )(i|we) (usually |normally |always |often |sometimes |never )?(drive|drove|used to drive)\b'  # not "I prefer we drive on the left lane", "could we drive in the rightmost lane"
  - 'i (wonder|bet|heard|read)|did you know'
  - 'can you hear me|(ring|call) you back|(bad|no|weak|terrible|poor) (phone )?signal|signal''?s? (is )?(terrible|awful|bad|weak|rubbish|poor|gone|dropping)|(phone|mobile|cell) signal'  # a phone call, not a traffic signal
  - '(?<!you )(?<!we )\bused to (be|have)\b'
  - '\bi (really |just )?(love|like|enjoy|adore) (how|the way)\b'
  - '(?<!since )(?<!from )(?<!than )(?<!than you did )(?<!than we did )(?<!than you were )(yesterday|last (week|night|time|year|month|weekend)|this morning|years? ago|days? ago)'  # "since yesterday": a state lasting till now; "sharper than you did last time": a comparison asked of now
  # someone the speaker knows is talk about them ("my cousin did 220 once"), but not as the one a
  # request is for ("you're scaring my mom", "so my friends can see us") nor a vehicle of theirs
  # ("follow my mom's car"), nor the one passing a request on ("my wife would like you to slow
  # down")
  - '(?<!scaring )(?<!scare )(?<!scared )(?<!upsetting )(?<!for )(my|his|her|their|your) (dad|mom|mum|father|mother|brother|sister|friend|wife|husband|son|daughter|boss|uncle|aunt|grandma|grandpa|grandfather|grandmother|colleague|neighbou?r|cousin|teacher)s?(?!''s)\b(?! (can|could|will|is sick|feels sick|gets sick|is scared|gets scared|(would|''d) (like|prefer|rather)|wants you|needs you|asks you|asked you|is asking you|says (you|could|can|would|please)|said (you|could|can|would|please))\b)'
  - '(lane|road) markings?'
  - 'potholes?'
  - 'dashboard'
  - '(needs?|need) (new|a new|replacing|fixing|repair\w*|a service|servicing|an oil change)'
  - '(mechanic|(?<!parking )(?<!multi-storey )(?<!underground )garage|repair shop|car wash|tyre shop|tire shop|oil change)'  # a parking garage is a place one drives in
  - '(i|we) (really )?(love|like|hate|enjoy|enjoyed|miss|loved|liked|hated)\w* (\w+ )?(driving|cars?|road trips?)'
  - 'audiobooks?'
  - 'playback'
  - 'bass'
  - 'climate'
  - 'thermostat'
  - 'blinds'
  - 'shades?'
  - 'books?'
  - 'games?'
  - 'story'
  - 'stories'
  - 'jokes?'
  - 'recipe\w*'
  - '(the )?news'
  - 'weather'
# A cabin thing named as the place where something happens ("the dog keeps sliding off the seat",
# "grandma is in the back seat") is the reason for a request, not what it is about.
places:
  - '(off|on|onto|into|in|from|across) (the|my|your|his|her|our|their|a) ((back|front|rear) )?seats?'
  # the weather as the reason: "it's a bit fast for my taste in this weather"
  - '(in|for|with|given|because of) (this|the|such|all this|that|weather like this) ?([\w-]+ )?(weather|conditions)\b'
  # "turn left after the Shell garage": a place on the way
  - '(after|past|before|at|by|near|behind|outside|opposite|for|to) (the|that|this|a) ([\w-]+ )?(garage|car wash|tyre shop|tire shop|mechanic)'
